// The velocity that scales MULES's interface compression, read from the phase fraction's
// solver dictionary (alphaControls) at every alpha solve:
//
//   compressionVelocity  mixture;    // default: interFoam's
//   compressionVelocity  dense;
//
// mixture (interFoam): phic = cAlpha |phi|/|Sf|, the mixture's normal velocity at the face.
// Over a deposit at rest that is the air's: its spurious currents (0.1-0.3 m/s over a heap at
// rest) compress the surface back and forth, and the thin tip of a deposit creeps forward.
//
// dense: phic = cAlpha |U_d . Sf|/|Sf|, U_d the velocity of the face's cell richer in the
// denser phase (the grains, a liquid): the interface is compressed at the speed the dense phase
// moves it. A moving front is compressed as before (there the two agree); the surface of a
// deposit at rest is not compressed at all. The compression flux stays conservative and
// bounded by MULES either way: only its size changes (docs/rest.md, "The face coupling").

const compressionVelocityType compressionVelocity
(
    compressionVelocityNames.getOrDefault
    (
        "compressionVelocity",
        mesh.solverDict(alpha1.name()),
        compressionVelocityType::mixture
    )
);

surfaceScalarField phic(mixture.cAlpha()*mag(phi/mesh.magSf()));

if (compressionVelocity == compressionVelocityType::dense)
{
    const volScalarField& alphaDense = (rho1.value() >= rho2.value() ? alpha1 : alpha2);
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const surfaceVectorField& Sf = mesh.Sf();
    const surfaceScalarField& magSf = mesh.magSf();

    // cAlpha times the normal velocity of the denser side of a face
    auto denseSide = [&]
    (
        const scalar aOwn, const scalar aNei,
        const vector& Uown, const vector& Unei,
        const vector& S, const scalar magS
    )
    {
        return mixture.cAlpha()*mag((aOwn >= aNei ? Uown : Unei) & S)/magS;
    };

    forAll(own, facei)
    {
        phic[facei] = denseSide
        (
            alphaDense[own[facei]], alphaDense[nei[facei]],
            U[own[facei]], U[nei[facei]], Sf[facei], magSf[facei]
        );
    }

    // processor (and other coupled) faces: the neighbour's alpha and U; the non-coupled
    // boundary faces are not compressed (below, as in interFoam)
    surfaceScalarField::Boundary& phicBf = phic.boundaryFieldRef();
    forAll(phicBf, patchi)
    {
        if (phicBf[patchi].coupled())
        {
            const scalarField aOwn(alphaDense.boundaryField()[patchi].patchInternalField());
            const scalarField aNei(alphaDense.boundaryField()[patchi].patchNeighbourField());
            const vectorField Uown(U.boundaryField()[patchi].patchInternalField());
            const vectorField Unei(U.boundaryField()[patchi].patchNeighbourField());
            const vectorField& Sp = Sf.boundaryField()[patchi];
            const scalarField& magSp = magSf.boundaryField()[patchi];

            forAll(phicBf[patchi], i)
            {
                phicBf[patchi][i] =
                    denseSide(aOwn[i], aNei[i], Uown[i], Unei[i], Sp[i], magSp[i]);
            }
        }
    }
}
