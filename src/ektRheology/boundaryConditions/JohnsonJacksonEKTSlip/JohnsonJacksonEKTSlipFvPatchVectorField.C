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

#include "JohnsonJacksonEKTSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::JohnsonJacksonEKTSlipFvPatchVectorField::
JohnsonJacksonEKTSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    coeffs_{1, 0, -1}
{
    refValue() = Zero;      // left unset by partialSlip's (p, iF) constructor
}


Foam::JohnsonJacksonEKTSlipFvPatchVectorField::
JohnsonJacksonEKTSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    coeffs_
    (
        ektWall::read
        (
            dict, typeName, false, wordList({"refValue", "valueFraction"})
        )
    )
{
    // No slip until the model's nuEKT exists; refValue: the wall velocity
    refValue() = Zero;      // left unset by partialSlip's (p, iF) constructor
    if (dict.found("refValue"))
    {
        refValue() = vectorField("refValue", dict, p.size());
        const vectorField nf(p.nf());
        forAll(nf, facei)
        {
            const vector& w = refValue()[facei];
            if (mag(w & nf[facei]) > 1e-12*mag(w))
            {
                FatalIOErrorInFunction(dict)
                    << "Patch " << p.name() << ": " << typeName
                    << " refValue " << w << " (the wall velocity [m/s])"
                    << " has a component " << (w & nf[facei])
                    << " normal to the wall at face " << facei
                    << "; legal: tangential to the patch (the wall"
                    << " neither enters nor leaves the grains)"
                    << exit(FatalIOError);
            }
        }
    }
    // The slip fraction of the last step (written, so that a restart's
    // first gradient of U is the uninterrupted run's: interFoam forms the
    // strain rate, hence the wall's stress ratio muEKT, before the first
    // momentum equation updates it); no slip when absent
    valueFraction() = 1;
    if (dict.found("valueFraction"))
    {
        valueFraction() = scalarField("valueFraction", dict, p.size());
    }
    if (dict.found("value"))
    {
        fvPatchVectorField::operator=
        (
            vectorField("value", dict, p.size())
        );
    }
    else
    {
        evaluate();
    }
}


Foam::JohnsonJacksonEKTSlipFvPatchVectorField::
JohnsonJacksonEKTSlipFvPatchVectorField
(
    const JohnsonJacksonEKTSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    coeffs_(ptf.coeffs_)
{}


Foam::JohnsonJacksonEKTSlipFvPatchVectorField::
JohnsonJacksonEKTSlipFvPatchVectorField
(
    const JohnsonJacksonEKTSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    coeffs_(ptf.coeffs_)
{}


Foam::JohnsonJacksonEKTSlipFvPatchVectorField::
JohnsonJacksonEKTSlipFvPatchVectorField
(
    const JohnsonJacksonEKTSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    coeffs_(ptf.coeffs_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::JohnsonJacksonEKTSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    scalar c1, c4, K, d, nuS;
    if (ektWall::constants(patch(), typeName, c1, c4, K, d, nuS))
    {
        const scalar pi = constant::mathematical::pi;
        const scalar nuMax = coeffs_.nuMax > 0 ? coeffs_.nuMax : nuS;
        const scalarField& nuw =
            patch().lookupPatchField<volScalarField, scalar>("nuEKT");
        const scalarField& delta = patch().deltaCoeffs();
        scalarField& f = valueFraction();

        forAll(f, facei)
        {
            const scalar nu = max(nuw[facei], SMALL);
            const scalar c =
                pi*std::sqrt(3.0)*coeffs_.specularity
               /(6.0*c1*K*d*nu*nuMax);
            f[facei] = c/(c + delta[facei]);
        }
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::JohnsonJacksonEKTSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    ektWall::write(os, coeffs_, false);
    refValue().writeEntry("refValue", os);
    valueFraction().writeEntry("valueFraction", os);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        JohnsonJacksonEKTSlipFvPatchVectorField
    );
}


// ************************************************************************* //
