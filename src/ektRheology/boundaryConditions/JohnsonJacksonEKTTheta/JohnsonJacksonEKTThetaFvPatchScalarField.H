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
    Foam::JohnsonJacksonEKTThetaFvPatchScalarField

Description
    Johnson & Jackson (1987) energy flux for the granular temperature of
    transportModel granularEKT: the flux into the flow
    \verbatim
        q_in = p Theta^1/2 B_w,
        B_w  = 6 mu^2 c1 nu nu_max/(pi sqrt(3) phi')
             - pi sqrt(3) (1 - e_w^2)/(4 c1 nu nu_max)
    \endverbatim
    (nu, mu = s/p: the model's nuEKT and muEKT on the patch), with the
    conductivity d (c4/c1) p/Theta^1/2 is the Robin condition on the
    outward normal derivative
    \verbatim
        snGrad(Theta) = beta Theta,   beta = c1 B_w/(c4 d)
    \endverbatim
    as ektfoam.non_local's base condition a V' = B_w V.  Draining walls
    (beta < 0) are implicit: mixed with refValue 0, valueFraction
    -beta/(deltaCoeffs - beta); feeding walls (beta > 0) impose the
    gradient beta Theta_b with the boundary value of the last iteration.

Usage
    \table
        Property    | Description                          | Required | Default
        specularity | phi', (0, 1]                          | yes |
        restitution | particle-wall restitution e_w, [0, 1] | yes |
        nu_max      | packing of the wall's g0, (0.4, 0.64) | no  | nu_s
    \endtable
    Any other entry (a misspelling) is a FatalIOError naming it and the
    legal ones; write() writes back every entry read.  With
    JohnsonJacksonEKTSlip on the same patch of U, specularity and nu_max
    must be the same (granularEKT checks it when it is read).
    \verbatim
    base
    {
        type            JohnsonJacksonEKTTheta;
        specularity     1;
        restitution     0.7;
        value           uniform 1e-4;
    }
    \endverbatim

SourceFiles
    JohnsonJacksonEKTThetaFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef JohnsonJacksonEKTThetaFvPatchScalarField_H
#define JohnsonJacksonEKTThetaFvPatchScalarField_H

#include "mixedFvPatchFields.H"
#include "ektWallConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
          Class JohnsonJacksonEKTThetaFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class JohnsonJacksonEKTThetaFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private data

        //- Specularity, restitution, nu_max
        ektWall::coefficients coeffs_;


public:

    //- Runtime type information
    TypeName("JohnsonJacksonEKTTheta");


    // Constructors

        //- Construct from patch and internal field
        JohnsonJacksonEKTThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        JohnsonJacksonEKTThetaFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        JohnsonJacksonEKTThetaFvPatchScalarField
        (
            const JohnsonJacksonEKTThetaFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        JohnsonJacksonEKTThetaFvPatchScalarField
        (
            const JohnsonJacksonEKTThetaFvPatchScalarField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new JohnsonJacksonEKTThetaFvPatchScalarField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        JohnsonJacksonEKTThetaFvPatchScalarField
        (
            const JohnsonJacksonEKTThetaFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new JohnsonJacksonEKTThetaFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- The Johnson-Jackson coefficients
        const ektWall::coefficients& coefficients() const
        {
            return coeffs_;
        }

        //- Update the coefficients of the mixed condition
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
