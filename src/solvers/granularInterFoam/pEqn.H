{
    // projection: 1/A of the time derivative alone (dt/rho for Euler); diagonal: interFoam's
    // 1/A of the whole momentum matrix (pressureCorrection.H says why it matters)
    tmp<volScalarField> trA
    (
        projection
      ? 1.0/fvVectorMatrix(fvm::ddt(rho, U)).A()
      : 1.0/UEqn.A()
    );

    if (correctPhi)
    {
        rAU.ref() = trA();
    }
    else
    {
        rAU = trA;
    }

    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU()));

    // The face forces the predictor was solved with (UEqn.H): surface tension, gravity and the
    // old pressure
    const surfaceScalarField Ff
    (
        (
            mixture.surfaceTensionForce()
          - ghf*fvc::snGrad(rho)
          - fvc::snGrad(p_rgh)
        )*mesh.magSf()
    );

    // faceCoupling viscous (projection only, pressureCorrection.H): the predictor's velocity
    // itself, and below its flux with the Rhie-Chow part weighted by 1/A of the whole
    // momentum matrix
    const bool viscousFaces = projection && faceCoupling == faceCouplingType::viscous;

    // projection: the predictor's velocity less the old pressure and body forces it was
    // solved with (the same reconstruct as UEqn.H), so that the corrector adds the increment
    volVectorField HbyA
    (
        constrainHbyA
        (
            viscousFaces
          ? tmp<volVectorField>(U)
          : projection
          ? U - rAU()*fvc::reconstruct(Ff)
          : rAU()*UEqn.H(),
            U,
            p_rgh
        )
    );

    // the flux the pressure equation makes divergence-free; under the viscous coupling with
    // the old pressure's own flux added back (phiP0), so that the corrector adds the increment
    tmp<surfaceScalarField> tphiP0;
    tmp<surfaceScalarField> tphiHbyA;
    if (viscousFaces)
    {
        const volScalarField rAUA(1.0/UEqn.A());
        tphiP0 = new surfaceScalarField("phiP0", rAUf*fvc::snGrad(p_rgh)*mesh.magSf());
        tphiHbyA = new surfaceScalarField
        (
            "phiHbyA",
            fvc::flux(HbyA)
          + fvc::interpolate(rAUA)*Ff - fvc::flux(rAUA*fvc::reconstruct(Ff))
          + MRF.zeroFilter(fvc::interpolate(rho*rAUA)*fvc::ddtCorr(U, phi, Uf))
          + tphiP0()
        );
    }
    else
    {
        tphiHbyA = new surfaceScalarField
        (
            "phiHbyA",
            fvc::flux(HbyA)
          + MRF.zeroFilter(fvc::interpolate(rho*rAU())*fvc::ddtCorr(U, phi, Uf))
        );
    }
    surfaceScalarField& phiHbyA = tphiHbyA.ref();
    MRF.makeRelative(phiHbyA);

    if (p_rgh.needReference())
    {
        fvc::makeRelative(phiHbyA, U);
        adjustPhi(phiHbyA, U, p_rgh);
        fvc::makeAbsolute(phiHbyA, U);
    }

    // the body forces' flux (in phiHbyA already under the viscous coupling, whose corrector
    // adds back the old pressure's flux instead)
    surfaceScalarField phig
    (
        viscousFaces
      ? tphiP0
      : (mixture.surfaceTensionForce() - ghf*fvc::snGrad(rho))*rAUf*mesh.magSf()
    );

    if (!viscousFaces)
    {
        phiHbyA += phig;
    }

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAUf, MRF);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAU()*fvc::reconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    // Correct Uf if the mesh is moving
    fvc::correctUf(Uf, U, phi);

    // Make the fluxes relative to the mesh motion
    fvc::makeRelative(phi, U);

    p == p_rgh + rho*gh;

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p",
            p.dimensions(),
            pRefValue - getRefCellValue(p, pRefCell)
        );
        p_rgh = p - rho*gh;
    }

    if (!correctPhi)
    {
        rAU.clear();
    }
}
