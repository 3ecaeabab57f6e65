/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | www.openfoam.com
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Modified (2026) by ektFoam: the projection pressure correction, its face coupling, the
    compression velocity, a bitwise restart
-------------------------------------------------------------------------------
License
    This file is part of OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    OpenFOAM is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with OpenFOAM.  If not, see <http://www.gnu.org/licenses/>.

Application
    granularInterFoam

    interFoam (OpenFOAM v1912) with changes for granular flows, by ektFoam: the pressure
    correction can be an incremental projection (pressureCorrection.H, the default), under
    which a deposit at the viscosity cap comes to rest with the momentum predictor on and a
    Courant-number time step. pressureCorrection diagonal is interFoam itself.
    And (faceCoupling viscous): the Rhie-Chow part of the projection's face flux weighted by
    1/A of the whole momentum matrix, so that a deposit at the viscosity cap is not moved by
    its flux faster than by its velocity. And (compressionVelocity dense, in the phase
    fraction's solver dictionary): MULES's interface compression at the dense phase's velocity
    (interfaceCompression.H), so that the air's spurious currents do not stir a resting surface.

Group
    grpMultiphaseSolvers

Description
    Solver for two incompressible, isothermal immiscible fluids using a VOF
    (volume of fluid) phase-fraction based interface capturing approach,
    with optional mesh motion and mesh topology changes including adaptive
    re-meshing.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "fvcSmooth.H"

// The pressure corrections granularInterFoam offers (pressureCorrection.H)
enum class pressureCorrectionType { projection, diagonal };

// The Rhie-Chow coefficients of the projection's face flux (pressureCorrection.H)
enum class faceCouplingType { inertial, viscous };

// The velocity that scales the interface compression (interfaceCompression.H)
enum class compressionVelocityType { mixture, dense };

static const Foam::Enum<compressionVelocityType> compressionVelocityNames
({
    { compressionVelocityType::mixture, "mixture" },
    { compressionVelocityType::dense, "dense" },
});

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for two incompressible, isothermal immiscible fluids"
        " using VOF phase-fraction based interface capturing.\n"
        "With optional mesh motion and mesh topology changes including"
        " adaptive re-meshing."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createAlphaFluxes.H"
    #include "initCorrectPhi.H"
    #include "createUfIfPresent.H"

    turbulence->validate();

    {
        // refuse a projection without the predictor before the first step
        #include "pressureCorrection.H"
        Info<< "pressureCorrection " << pressureCorrectionNames[pressureCorrection];
        if (projection)
        {
            Info<< ", faceCoupling " << faceCouplingNames[faceCoupling];
        }
        // read here too, so that a misspelt value stops the run before the first step
        Info<< ", compressionVelocity "
            << compressionVelocityNames
               [
                   compressionVelocityNames.getOrDefault
                   (
                       "compressionVelocity",
                       mesh.solverDict(alpha1.name()),
                       compressionVelocityType::mixture
                   )
               ]
            << nl << endl;
    }

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                mesh.update();

                if (mesh.changing())
                {
                    // Do not apply previous time-step mesh compression flux
                    // if the mesh topology changed
                    if (mesh.topoChanging())
                    {
                        talphaPhi1Corr0.clear();
                    }

                    gh = (g & mesh.C()) - ghRef;
                    ghf = (g & mesh.Cf()) - ghRef;

                    MRF.update();

                    if (correctPhi)
                    {
                        // Calculate absolute flux
                        // from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Make the flux relative to the mesh motion
                        fvc::makeRelative(phi, U);

                        mixture.correct();
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            mixture.correct();

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            #include "pressureCorrection.H"

            // --- Pressure corrector loop (one pass is the whole projection)
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
