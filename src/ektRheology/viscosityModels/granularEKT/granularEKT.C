/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | ektFoam: granular rheology from extended kinetic
   \\    /   O peration     | theory for OpenFOAM
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 ektFoam authors
-------------------------------------------------------------------------------
License
    This file is part of ektFoam, built on OpenFOAM.

    ektFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    ektFoam is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with ektFoam.  If not, see <http://www.gnu.org/licenses/>.

    SPDX-License-Identifier: GPL-3.0-or-later


\*---------------------------------------------------------------------------*/

#include "granularEKT.H"
#include "addToRunTimeSelectionTable.H"
#include "ektDictionaryIO.H"
#include "fvm.H"
#include "fvc.H"
#include "fvScalarMatrix.H"
#include "surfaceFields.H"
#include "fvMesh.H"
#include "Time.H"
#include "lduMatrix.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularEKT, 0);
    addToRunTimeSelectionTable
    (
        viscosityModel,
        granularEKT,
        dictionary
    );
}
}

const Foam::word Foam::viscosityModels::granularEKT::coeffsName
(
    "granularEKTCoeffs"
);

namespace
{
    // The keywords of granularEKTCoeffs (ektEval -keywords lists them)
    Foam::ektIO::addKeywords addGranularEKTKeywords
    (
        "viscosityModel",
        "granularEKT",
        {"Theta", "ThetaMin", "nuEffMax", "nThetaIter", "conduction",
         "ddtTheta"}
    );

    // A Switch-like entry: on/off, true/false, yes/no
    bool getSwitch
    (
        const Foam::dictionary& dict,
        const Foam::word& key,
        const bool deflt
    )
    {
        using namespace Foam;
        const entry* ePtr = ektIO::find(dict, key);
        if (!ePtr)
        {
            return deflt;
        }
        const word value(dict.get<word>(key, keyType::LITERAL));
        const Switch sw(value, true);
        if (!sw.valid())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' = " << value << " is not legal:"
                << " legal " << key << " is on or off" << nl
                << "    in dictionary " << dict.name() << nl
                << exit(FatalIOError);
        }
        return bool(sw);
    }

    // The names a table of OpenFOAM's run-time selection knows, sorted
    template<class Table>
    Foam::wordList tableNames(const Table* table)
    {
        return table ? table->sortedToc() : Foam::wordList();
    }

    // Is 'name' in a symmetric (or asymmetric) table of lduMatrix::Type?
    template<class Type>
    bool inTable(const Foam::word& name, const bool symmetric)
    {
        return symmetric
          ? (Type::symMatrixConstructorTablePtr_
          && Type::symMatrixConstructorTablePtr_->found(name))
          : (Type::asymMatrixConstructorTablePtr_
          && Type::asymMatrixConstructorTablePtr_->found(name));
    }

    template<class Type>
    Foam::string legalNames(const bool symmetric)
    {
        const Foam::wordList names
        (
            symmetric
          ? tableNames(Type::symMatrixConstructorTablePtr_)
          : tableNames(Type::asymMatrixConstructorTablePtr_)
        );
        Foam::string out;
        forAll(names, i)
        {
            out += (i ? ", " : "") + names[i];
        }
        return out;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::IOobject Foam::viscosityModels::granularEKT::ThetaIO
(
    const dictionary& viscosityProperties,
    const volVectorField& U
)
{
    // Before anything else of the model: in interFoam the missing 0/Theta
    // would be reported first and hide the real problem
    if (viscosityProperties.parent().found("phases", keyType::LITERAL))
    {
        FatalIOErrorInFunction(viscosityProperties)
            << "transportModel granularEKT is single-phase only (pimpleFoam,"
            << " simpleFoam, nonNewtonianIcoFoam): its Theta equation has"
            << " no phase fraction, so in interFoam it would carry"
            << " granular temperature through the air and across the"
            << " interface." << nl
            << "    For the granular phase " << viscosityProperties.dictName()
            << " of interFoam use transportModel granularMuI (the local"
            << " mu(I) of the same theory)" << nl
            << exit(FatalIOError);
    }
    word name("Theta");
    if (viscosityProperties.isDict(coeffsName))
    {
        name = ektIO::getWordOrDefault
        (
            viscosityProperties.subDict(coeffsName), "Theta", "Theta"
        );
    }
    IOobject io
    (
        name,
        U.time().timeName(),
        U.mesh(),
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    if (!io.typeHeaderOk<volScalarField>(true))
    {
        FatalErrorInFunction
            << "transportModel granularEKT: cannot read the granular"
            << " temperature field '" << name << "' of time "
            << U.time().timeName() << " (" << io.objectPath() << ")." << nl
            << "    Write " << U.time().timeName() << "/" << name
            << ": a volScalarField with dimensions [0 2 -2 0 0 0 0] (m2/s2),"
            << " e.g. internalField uniform 1e-4;" << nl
            << "    boundaryField: walls JohnsonJacksonEKTTheta (or"
            << " zeroGradient: adiabatic), free surface zeroGradient (zero"
            << " flux), cyclic patches cyclic, empty patches empty." << nl
            << exit(FatalError);
    }
    return io;
}


void Foam::viscosityModels::granularEKT::readEKTCoeffs
(
    const dictionary& viscosityProperties
)
{
    const ektTheory* theory = rheology_.law().theory();
    if (!theory)
    {
        FatalIOErrorInFunction(viscosityProperties)
            << "transportModel granularEKT needs a law built on extended"
            << " kinetic theory in " << granularRheology::coeffsName
            << " (law EKTdirect or EKTtable); law "
            << rheology_.law().type() << " has none" << nl
            << exit(FatalIOError);
    }
    if (rheology_.lowIBranch())
    {
        FatalIOErrorInFunction(viscosityProperties)
            << "transportModel granularEKT: lowIRegularisation must be none"
            << " (the non-local model forms its stress from Theta, not from"
            << " a mu(I) curve)" << nl
            << exit(FatalIOError);
    }

    const dictionary emptyDict;
    const dictionary& coeffs =
        viscosityProperties.isDict(coeffsName)
      ? viscosityProperties.subDict(coeffsName)
      : emptyDict;

    wordHashSet legal
    (
        ektIO::registeredKeywords("viscosityModel", "granularEKT")
    );
    ektIO::checkKeywords(coeffs, legal, "transportModel granularEKT");

    const scalar ThetaMin = ektIO::getScalarOrDefault
    (
        coeffs, "ThetaMin", sqr(dimVelocity), ektIO::range::gt(0),
        "granular temperature floor [m2/s2]", 1e-10
    );
    const scalar nuEffMax = ektIO::getScalarOrDefault
    (
        coeffs, "nuEffMax", dimViscosity, ektIO::range::gt(0),
        "viscosity cap [m2/s]", 1e4
    );
    const scalar nIter = ektIO::getScalarOrDefault
    (
        coeffs, "nThetaIter", dimless, ektIO::range::closed(1, 100),
        "Theta passes per correct() [-]", 1
    );
    if (nIter != std::floor(nIter))
    {
        ektIO::rangeError
        (
            coeffs, "nThetaIter", nIter, "an integer 1 ... 100",
            "Theta passes per correct() [-]"
        );
    }

    ThetaMin_ = ThetaMin;
    nuEffMax_ = nuEffMax;
    nThetaIter_ = label(nIter);
    conduction_ = getSwitch(coeffs, "conduction", true);
    ddtTheta_ = getSwitch(coeffs, "ddtTheta", true);
    closures_.reset(new ektNonLocal(*theory));

    const ektNonLocal& c = *closures_;
    constants_.clear();
    constants_.add("c1", c.c1());
    constants_.add("c2", c.c2());
    constants_.add("c3", c.c3());
    constants_.add("c4", c.c4());
    constants_.add("K", c.K());
    constants_.add("nu_s", c.nu_s());
    constants_.add("d", rheology_.d());
    constants_.add("ThetaMin", ThetaMin_);

    checkThetaSolvers();

    Info<< "granularEKT " << name_ << ": Theta field " << Theta_.name()
        << ", ThetaMin " << ThetaMin_ << " m2/s2, nuEffMax " << nuEffMax_
        << " m2/s, nThetaIter " << nThetaIter_ << ", conduction "
        << (conduction_ ? "on" : "off") << ", ddtTheta "
        << (ddtTheta_ ? "on" : "off") << nl
        << "    c1 " << c.c1() << " c2 " << c.c2() << " c3 " << c.c3()
        << " c4 " << c.c4() << " (M " << c.M() << "), K " << c.K()
        << ", R " << c.R() << endl;
}


void Foam::viscosityModels::granularEKT::checkThetaSolvers() const
{
    // The Theta matrix: diagonal without conduction and transport,
    // symmetric with conduction only (laplacian + Sp; the wall conditions
    // add to the diagonal and the source), asymmetric with the transport
    // term div(phi, Theta). OpenFOAM picks solver, preconditioner and
    // smoother by name from that matrix type's table (lduMatrix::solver::New)
    // and stops in the first time step with "Unknown symmetric matrix
    // preconditioner type DILU" when the fvSolution entry does not fit:
    // said here at read time, with the cause and what to write
    if (!conduction_ && !ddtTheta_)
    {
        return;     // diagonal: any entry (OpenFOAM's diagonalSolver)
    }
    const bool symmetric = !ddtTheta_;
    const fvMesh& mesh = U_.mesh();
    if (!mesh.solutionDict().isDict("solvers"))
    {
        return;
    }
    const dictionary& solvers = mesh.solutionDict().subDict("solvers");
    const word kind(symmetric ? "symmetric" : "asymmetric");
    const word why
    (
        symmetric
      ? "ddtTheta off leaves conduction and dissipation only"
      : "ddtTheta on: the transport term div(phi,Theta) is asymmetric"
    );

    for (const bool final : {false, true})
    {
        const word name(Theta_.select(final));
        if (!solvers.found(name))
        {
            continue;   // OpenFOAM names a missing entry itself
        }
        const dictionary& sd = solvers.subDict(name);
        struct part { word key; word value; bool ok; string legal; };
        List<part> parts;
        if (sd.found("solver", keyType::LITERAL))
        {
            const word v(sd.get<word>("solver", keyType::LITERAL));
            parts.append
            ({
                "solver", v, inTable<lduMatrix::solver>(v, symmetric),
                legalNames<lduMatrix::solver>(symmetric)
            });
        }
        if (sd.found("preconditioner", keyType::LITERAL))
        {
            const word v(lduMatrix::preconditioner::getName(sd));
            parts.append
            ({
                "preconditioner", v,
                inTable<lduMatrix::preconditioner>(v, symmetric),
                legalNames<lduMatrix::preconditioner>(symmetric)
            });
        }
        if (sd.found("smoother", keyType::LITERAL))
        {
            const word v(lduMatrix::smoother::getName(sd));
            parts.append
            ({
                "smoother", v, inTable<lduMatrix::smoother>(v, symmetric),
                legalNames<lduMatrix::smoother>(symmetric)
            });
        }
        for (const part& pt : parts)
        {
            if (!pt.ok)
            {
                FatalIOErrorInFunction(sd)
                    << "transportModel granularEKT: the Theta matrix is "
                    << kind << " (" << why << "), and fvSolution solvers/"
                    << name << " has " << pt.key << " " << pt.value
                    << ", which OpenFOAM has for "
                    << (symmetric ? "asymmetric" : "symmetric")
                    << " matrices only." << nl
                    << "    Legal " << pt.key << " for "
                    << (symmetric ? "a " : "an ") << kind << " matrix: " << pt.legal.c_str() << nl
                    << "    e.g. " << name << " { solver "
                    << (symmetric ? "PCG; preconditioner DIC;"
                                  : "PBiCGStab; preconditioner DILU;")
                    << " tolerance 1e-14; relTol 0; }" << nl
                    << exit(FatalIOError);
            }
        }
    }
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::granularEKT::reducedPressure() const
{
    bool kinematic = false;
    const volScalarField* pPtr = lookupPressure(kinematic);
    // NaN/Inf in U or p: FatalError before max() compares a NaN (SIGFPE)
    checkFinite(pPtr);
    const scalar rho = rheology_.rho();
    const scalar rhoP = rheology_.rho_p();
    const scalar pMin = rheology_.pMin();

    tmp<volScalarField> tP
    (
        volScalarField::New
        (
            "granularEKT:P",
            U_.mesh(),
            dimensionedScalar("pMin", sqr(dimVelocity), pMin/rhoP)
        )
    );
    if (pPtr)
    {
        volScalarField& P = tP.ref();
        const scalar fac = kinematic ? rho : 1;
        P.primitiveFieldRef() = max(fac*pPtr->primitiveField(), pMin)/rhoP;
        forAll(P.boundaryField(), patchi)
        {
            P.boundaryFieldRef()[patchi] =
                max(fac*pPtr->boundaryField()[patchi], pMin)/rhoP;
        }
    }
    return tP;
}


void Foam::viscosityModels::granularEKT::updateState
(
    const volScalarField& P,
    const volScalarField& gammaDot,
    const bool cells
)
{
    const ektNonLocal& c = *closures_;
    const scalar d = rheology_.d();
    const scalar K = c.K();
    const scalar TMin = ThetaMin_;

    auto state = [&]
    (
        const UList<scalar>& Pl,
        const UList<scalar>& gdl,
        const UList<scalar>& Tl,
        UList<scalar>& nul,
        UList<scalar>& mul,
        UList<scalar>& elll
    )
    {
        forAll(nul, i)
        {
            const scalar T = std::isfinite(Tl[i]) ? max(Tl[i], TMin) : TMin;
            const scalar V = std::sqrt(T);
            scalar nu, x;
            c.volumeFraction(Pl[i]/T, nu, x);
            const scalar g =
                (std::isfinite(gdl[i]) && gdl[i] > 0) ? gdl[i] : 0;
            const scalar r = d*g/V;
            nul[i] = nu;
            mul[i] = K*r;
            elll[i] = c.ell(nu, r);
        }
    };

    if (cells)
    {
        state
        (
            P.primitiveField(), gammaDot.primitiveField(),
            Theta_.primitiveField(), nuEKT_.primitiveFieldRef(),
            muEKT_.primitiveFieldRef(), ell_.primitiveFieldRef()
        );
    }
    forAll(nuEKT_.boundaryField(), patchi)
    {
        state
        (
            P.boundaryField()[patchi], gammaDot.boundaryField()[patchi],
            Theta_.boundaryField()[patchi], nuEKT_.boundaryFieldRef()[patchi],
            muEKT_.boundaryFieldRef()[patchi], ell_.boundaryFieldRef()[patchi]
        );
    }
}


void Foam::viscosityModels::granularEKT::solveTheta
(
    const volScalarField& P,
    const volScalarField& gammaDot
)
{
    const ektNonLocal& c = *closures_;
    const dimensionedScalar d("d", dimLength, rheology_.d());
    const dimensionedScalar TMin("ThetaMin", sqr(dimVelocity), ThetaMin_);

    const volScalarField V(sqrt(max(Theta_, TMin)));

    // The local source S(Theta) = production - dissipation,
    //   production  = K d P gammaDot^2/Theta^1/2                ~ Theta^-1/2
    //   dissipation = (c3/c1) P Theta^1/2/(d ell), ell = max(1, L* r),
    //                 r = d gammaDot/Theta^1/2: ~ Theta^3/2 where ell = 1,
    //                 ~ Theta where ell > 1 (q = 3/2 or 1),
    // goes into the matrix in one of two forms, both with the balance itself
    // as fixed point (the steady states do not depend on the choice), both
    // keeping Theta > 0 (positive diagonal, source >= 0):
    // - Picard (explicit production, dissipation with the coefficient of
    //   the previous Theta0): where ell0 = 1 it reaches the local balance in
    //   one solve from any Theta0; from a hot cell where ell0 > 1 it falls to
    //   Theta_eq (Theta_eq/Theta0)^1/2, below the balance, and from a cold
    //   one it jumps above it (a jump ~ Theta0^-1/2): an oscillation that,
    //   without conduction to spread it, made one-cell shear bands and then
    //   SIGFPE (conduction off, 256 cells, 1e-3 s, even with 4 pressure
    //   correctors);
    // - Newton about Theta0, S ~ S0 + S'(Theta0)(Theta - Theta0):
    //   (prod0/2 + q diss0)/Theta0 in the matrix, (3/2) prod0 + (q - 1) diss0
    //   explicit: Theta moves at most 3-fold per solve and converges
    //   quadratically near the balance.
    // Newton is used without conduction (every cell at its local balance)
    // and, with conduction, where dissipation >= production (a cell above
    // its local balance). Where production > dissipation with conduction
    // (the excess conducted away, e.g. to a base that drains energy) the
    // production stays explicit: Newton there lagged the conductive balance
    // (a layer decelerating below h_stop kept 70 % more velocity after 3 s
    // than the time-converged run; explicit: 2e-5). docs/non-local.md,
    // "Robustness"
    const volScalarField::Internal T0(max(Theta_(), TMin));
    const volScalarField::Internal prod
    (
        c.K()*d*P()*sqr(gammaDot())/V()
    );
    const volScalarField::Internal dissCoeff
    (
        (c.c3()/c.c1())*P()/(d*ell_()*V())
    );
    // Newton weights: w on the production, qm = w (q - 1) on the dissipation
    volScalarField::Internal w
    (
        IOobject
        (
            "granularEKT:newton",
            U_.time().timeName(),
            U_.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        U_.mesh(),
        dimensionedScalar(dimless, Zero)
    );
    volScalarField::Internal qm(w);
    forAll(w, i)
    {
        if (!conduction_ || prod[i] <= dissCoeff[i]*T0[i])
        {
            w[i] = 1;
            qm[i] = (ell_[i] > 1) ? 0 : 0.5;
        }
    }

    fvScalarMatrix TEqn
    (
        fvm::Sp(0.5*w*prod/T0 + (1 + qm)*dissCoeff, Theta_)
      - (1 + 0.5*w)*prod - qm*dissCoeff*T0
    );
    if (conduction_)
    {
        const volScalarField kappa("kappaTheta", (c.c4()/c.c1())*d*P/V);
        TEqn -= fvm::laplacian(kappa, Theta_);
    }
    if (ddtTheta_)
    {
        TEqn +=
            (1.5*nuEKT_())
           *(
                fvm::ddt(Theta_)
              + fvm::div(phi_, Theta_)
              - fvm::Sp(fvc::div(phi_), Theta_)
            );
    }
    TEqn.relax();
    TEqn.solve();

    scalarField& T = Theta_.primitiveFieldRef();
    forAll(T, i)
    {
        if (!std::isfinite(T[i]) || T[i] < ThetaMin_)
        {
            T[i] = ThetaMin_;
        }
    }
    Theta_.correctBoundaryConditions();
}


void Foam::viscosityModels::granularEKT::updateNu(const volScalarField& P)
{
    const scalar f =
        closures_->K()*rheology_.d()*rheology_.rho_p()/rheology_.rho();
    const scalar TMin = ThetaMin_;
    const scalar cap = nuEffMax_;

    auto eval = [&]
    (
        const UList<scalar>& Pl,
        const UList<scalar>& Tl,
        UList<scalar>& nul,
        label& nCap,
        label& nFloor
    )
    {
        forAll(nul, i)
        {
            scalar T = Tl[i];
            if (!std::isfinite(T) || T <= TMin)
            {
                T = TMin;
                ++nFloor;
            }
            const scalar nu = f*Pl[i]/std::sqrt(T);
            if (nu >= cap)
            {
                nul[i] = cap;
                ++nCap;
            }
            else
            {
                nul[i] = nu;
            }
        }
    };

    nCap_ = 0;
    nFloor_ = 0;
    eval
    (
        P.primitiveField(), Theta_.primitiveField(),
        nu_.primitiveFieldRef(), nCap_, nFloor_
    );
    forAll(nu_.boundaryField(), patchi)
    {
        label nc = 0, nf = 0;
        eval
        (
            P.boundaryField()[patchi], Theta_.boundaryField()[patchi],
            nu_.boundaryFieldRef()[patchi], nc, nf
        );
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::granularEKT::granularEKT
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularMuI(name, viscosityProperties, U, phi),
    ThetaMin_(1e-10),
    nuEffMax_(1e4),
    nThetaIter_(1),
    conduction_(true),
    ddtTheta_(true),
    closures_(),
    Theta_(ThetaIO(viscosityProperties, U), U.mesh()),
    nuEKT_
    (
        IOobject
        (
            "nuEKT",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    muEKT_
    (
        IOobject
        (
            "muEKT",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),
    ell_
    (
        IOobject
        (
            "ellEKT",
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        U.mesh(),
        dimensionedScalar("one", dimless, 1)
    ),
    constants_
    (
        IOobject
        (
            "granularEKTConstants",
            U.time().constant(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    )
{
    if (Theta_.dimensions() != sqr(dimVelocity))
    {
        FatalErrorInFunction
            << "transportModel granularEKT: field " << Theta_.name()
            << " has dimensions " << Theta_.dimensions() << "; legal is "
            << sqr(dimVelocity) << " (m2/s2)" << nl
            << exit(FatalError);
    }
    readEKTCoeffs(viscosityProperties);

    tmp<volScalarField> tP(reducedPressure());
    tmp<volScalarField> tgd(strainRate());
    updateState(tP(), tgd());
    updateNu(tP());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::viscosityModels::granularEKT::correct()
{
    tmp<volScalarField> tP(reducedPressure());
    tmp<volScalarField> tgd(strainRate());

    for (label k = 0; k < nThetaIter_; ++k)
    {
        updateState(tP(), tgd());
        solveTheta(tP(), tgd());
    }
    // The state of the new Theta: on the boundary always (the wall
    // conditions read nuEKT and muEKT there in the next momentum and Theta
    // solves); in the cells only at write time, since the next step
    // recomputes them from its own P and gammaDot before using them. Half
    // the volume-fraction inversions of a step, the same results bit for bit
    const Time& runTime = U_.time();
    updateState(tP(), tgd(), runTime.writeTime());
    updateNu(tP());
    if (runTime.writeTime() && runTime.timeIndex() != reportedTimeIndex_)
    {
        reportedTimeIndex_ = runTime.timeIndex();
        const label nCells = returnReduce(U_.mesh().nCells(), sumOp<label>());
        const label nCap = returnReduce(nCap_, sumOp<label>());
        const label nFloor = returnReduce(nFloor_, sumOp<label>());
        Info<< "granularEKT " << name_ << ": " << nCells << " cells, "
            << nFloor << " at ThetaMin, " << nCap << " at nuEffMax" << endl;
    }
}


bool Foam::viscosityModels::granularEKT::read
(
    const dictionary& viscosityProperties
)
{
    granularMuI::read(viscosityProperties);
    readEKTCoeffs(viscosityProperties);
    return true;
}


// ************************************************************************* //
