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

#include "JohnsonJacksonEKTThetaFvPatchScalarField.H"
#include "ektNonLocal.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::JohnsonJacksonEKTThetaFvPatchScalarField::
JohnsonJacksonEKTThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    coeffs_{1, 1, -1}
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
}


Foam::JohnsonJacksonEKTThetaFvPatchScalarField::
JohnsonJacksonEKTThetaFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    coeffs_
    (
        ektWall::read
        (
            dict, typeName, true, wordList({"refGradient", "valueFraction"})
        )
    )
{
    // The coefficients of the last step (written, read back on a restart:
    // the gradient of Theta before the first solve is then the uninterrupted
    // run's); zero flux when absent
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = Zero;
    if (dict.found("refGradient") && dict.found("valueFraction"))
    {
        refGrad() = scalarField("refGradient", dict, p.size());
        valueFraction() = scalarField("valueFraction", dict, p.size());
    }
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=
        (
            scalarField("value", dict, p.size())
        );
    }
    else
    {
        fvPatchScalarField::operator=(patchInternalField());
    }
}


Foam::JohnsonJacksonEKTThetaFvPatchScalarField::
JohnsonJacksonEKTThetaFvPatchScalarField
(
    const JohnsonJacksonEKTThetaFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    coeffs_(ptf.coeffs_)
{}


Foam::JohnsonJacksonEKTThetaFvPatchScalarField::
JohnsonJacksonEKTThetaFvPatchScalarField
(
    const JohnsonJacksonEKTThetaFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    coeffs_(ptf.coeffs_)
{}


Foam::JohnsonJacksonEKTThetaFvPatchScalarField::
JohnsonJacksonEKTThetaFvPatchScalarField
(
    const JohnsonJacksonEKTThetaFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    coeffs_(ptf.coeffs_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::JohnsonJacksonEKTThetaFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    scalar c1, c4, K, d, nuS;
    if (ektWall::constants(patch(), typeName, c1, c4, K, d, nuS))
    {
        const scalar nuMax = coeffs_.nuMax > 0 ? coeffs_.nuMax : nuS;
        const scalarField& nuw =
            patch().lookupPatchField<volScalarField, scalar>("nuEKT");
        const scalarField& muw =
            patch().lookupPatchField<volScalarField, scalar>("muEKT");
        const scalarField& delta = patch().deltaCoeffs();
        const scalarField& Tb = *this;

        forAll(Tb, facei)
        {
            const scalar nu = max(nuw[facei], SMALL);
            const scalar beta =
                c1
               *ektNonLocal::wallB
                (
                    c1, nu, muw[facei], coeffs_.specularity,
                    coeffs_.restitution, nuMax
                )
               /(c4*d);
            refValue()[facei] = 0;
            if (beta <= 0)
            {
                valueFraction()[facei] = -beta/(delta[facei] - beta);
                refGrad()[facei] = 0;
            }
            else
            {
                valueFraction()[facei] = 0;
                refGrad()[facei] = beta*Tb[facei];
            }
        }
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::JohnsonJacksonEKTThetaFvPatchScalarField::write
(
    Ostream& os
) const
{
    fvPatchScalarField::write(os);
    ektWall::write(os, coeffs_, true);
    refGrad().writeEntry("refGradient", os);
    valueFraction().writeEntry("valueFraction", os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        JohnsonJacksonEKTThetaFvPatchScalarField
    );
}


// ************************************************************************* //
