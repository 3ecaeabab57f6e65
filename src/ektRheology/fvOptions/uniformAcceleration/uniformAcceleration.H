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

Class
    Foam::fv::uniformAcceleration

Description
    A uniform body acceleration a [m/s2] as a momentum source: rho a in a
    solver whose momentum equation carries the density (interFoam and
    granularInterFoam: rho is the mixture's, so the air gets its own weight
    and the grains theirs), a in a kinematic one (pimpleFoam).

    Why: on a periodic slope the component of gravity along the slope has a
    potential that is not periodic. interFoam writes gravity through p_rgh =
    p - rho g.x, so with constant/g tilted and cyclic patches along the slope
    the driving force is lost (p_rgh is forced periodic). The scene keeps
    constant/g normal to the plane and adds the along-slope part here
    (OpenFOAM's semiImplicitSource would add the same force per volume to
    grains and air; buoyancyForce reads constant/g itself).

Usage
    constant/fvOptions:
    \verbatim
        slope
        {
            type            uniformAcceleration;
            acceleration    (4.146 0 0);    // [m/s2] g sin(theta) along x
            // fields       (U);            // default (U)
        }
    \endverbatim

SourceFiles
    uniformAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef uniformAcceleration_H
#define uniformAcceleration_H

#include "fvOption.H"
#include "dimensionedVector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                     Class uniformAcceleration Declaration
\*---------------------------------------------------------------------------*/

class uniformAcceleration
:
    public option
{
    // Private data

        //- The acceleration [m/s2]
        dimensionedVector a_;


public:

    //- Runtime type information
    TypeName("uniformAcceleration");


    // Constructors

        //- Construct from explicit source name and mesh
        uniformAcceleration
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        //- No copy construct
        uniformAcceleration(const uniformAcceleration&) = delete;

        //- No copy assignment
        void operator=(const uniformAcceleration&) = delete;


    //- Destructor
    virtual ~uniformAcceleration() = default;


    // Member Functions

        //- The acceleration
        const dimensionedVector& acceleration() const
        {
            return a_;
        }

        //- a in a kinematic momentum equation
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- rho a in a momentum equation that carries the density
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read the source dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
