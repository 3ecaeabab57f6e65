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
    Foam::JohnsonJacksonEKTSlipFvPatchVectorField

Description
    Johnson & Jackson (1987) partial slip of the velocity for transportModel
    granularEKT: the wall shear stress
    s = (pi sqrt(3)/6) phi' (nu/nu_max) rho_p g0 Theta^1/2 u_slip, with the
    model's stress rho nu_eff du/dn = K d p/Theta^1/2 du/dn, is
    \verbatim
        u_slip = Theta^1/2 6 mu c1 nu nu_max/(pi sqrt(3) phi')
               = (du/dn)/c,     c = pi sqrt(3) phi'/(6 c1 K d nu nu_max)
    \endverbatim
    (nu: the model's nuEKT on the patch; independent of p and Theta), a
    partialSlip condition with valueFraction c/(c + deltaCoeffs).  It
    follows Johnson & Jackson (nu once), where OpenFOAM's
    JohnsonJacksonParticleSlip carries alpha^2.

    A moving wall: refValue (partialSlip's keyword) is the velocity of the
    wall, tangential to the patch, and u_slip the velocity of the grains
    relative to it, u_b - refValue = (1 - valueFraction)(u_c - refValue)
    (tutorials/nonLocal/shearCell).  JohnsonJacksonEKTTheta needs nothing
    more: its flux is written with the wall's stress ratio, which already
    carries u_slip.

Usage
    \table
        Property    | Description                          | Required | Default
        specularity | phi', (0, 1]                          | yes |
        nu_max      | packing of the wall's g0, (0.4, 0.64) | no  | nu_s
        refValue    | wall velocity [m/s], tangential       | no  | (0 0 0)
    \endtable
    Any other entry (a misspelling, restitution: the slip stress has none,
    it belongs to JohnsonJacksonEKTTheta) is a FatalIOError naming it and
    the legal ones; write() writes back every entry read.  With
    JohnsonJacksonEKTTheta on the same patch of Theta, specularity and
    nu_max must be the same (granularEKT checks it when it is read).
    \verbatim
    base
    {
        type            JohnsonJacksonEKTSlip;
        specularity     1;
        value           uniform (0 0 0);
    }
    topWall
    {
        type            JohnsonJacksonEKTSlip;
        specularity     0.2;
        refValue        uniform (1 0 0);    // the wall moves at 1 m/s along x
        value           uniform (1 0 0);
    }
    \endverbatim

SourceFiles
    JohnsonJacksonEKTSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef JohnsonJacksonEKTSlipFvPatchVectorField_H
#define JohnsonJacksonEKTSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"
#include "ektWallConstants.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
          Class JohnsonJacksonEKTSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class JohnsonJacksonEKTSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Specularity, nu_max
        ektWall::coefficients coeffs_;


public:

    //- Runtime type information
    TypeName("JohnsonJacksonEKTSlip");


    // Constructors

        //- Construct from patch and internal field
        JohnsonJacksonEKTSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        JohnsonJacksonEKTSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        JohnsonJacksonEKTSlipFvPatchVectorField
        (
            const JohnsonJacksonEKTSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        JohnsonJacksonEKTSlipFvPatchVectorField
        (
            const JohnsonJacksonEKTSlipFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new JohnsonJacksonEKTSlipFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        JohnsonJacksonEKTSlipFvPatchVectorField
        (
            const JohnsonJacksonEKTSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new JohnsonJacksonEKTSlipFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The Johnson-Jackson coefficients
        const ektWall::coefficients& coefficients() const
        {
            return coeffs_;
        }

        //- Update the slip fraction
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
