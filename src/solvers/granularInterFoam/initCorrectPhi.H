// interFoam v1912 initCorrectPhi.H, with one change by ektFoam: a flux read from a restart
// time is not projected again (bitwise restart).
tmp<volScalarField> rAU;

if (correctPhi)
{
    rAU = new volScalarField
    (
        IOobject
        (
            "rAU",
            runTime.timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("rAU", dimTime/dimDensity, 1)
    );

    #include "correctPhi.H"
}
else if
(
    !mesh.dynamic()
 && IOobject("phi", runTime.timeName(), mesh, IOobject::MUST_READ)
   .typeHeaderOk<surfaceScalarField>(true)
)
{
    // ektFoam: a restart continues the run bit for bit. The flux written at the end of the
    // last step is already the projected one; projecting it again (interFoam does) changes it
    // by the pcorr solver's round-off, and the restarted run departs from the uninterrupted one
    // (1e-14 after a step, 1e-10 by the end of a transient).
    Info<< "Continuing with the flux phi of time " << runTime.timeName()
        << " (no initial projection)" << nl << endl;
}
else
{
    CorrectPhi
    (
        U,
        phi,
        p_rgh,
        dimensionedScalar("rAUf", dimTime/rho.dimensions(), 1),
        geometricZeroField(),
        pimple
    );

    #include "continuityErrs.H"
}
