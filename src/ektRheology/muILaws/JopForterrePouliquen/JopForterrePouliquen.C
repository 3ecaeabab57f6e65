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

#include "JopForterrePouliquen.H"
#include "ektDictionaryIO.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{
    defineTypeNameAndDebug(JopForterrePouliquen, 0);
    addToRunTimeSelectionTable(muILaw, JopForterrePouliquen, dictionary);
    addMuILawKeywords
    (
        JopForterrePouliquen,
        {"mu_s", "mu_2", "I_0", "mu_inf"}
    );
}
}


const Foam::scalar Foam::muILaws::JopForterrePouliquen::searchEndI = 1e3;


const char* const Foam::muILaws::JopForterrePouliquen::meaningMuInf =
    "high-I term of Barker & Gray (2017), mu -> mu_inf I at large I [-];"
    " a slope of the order of 0.05 (OpenFOAM-muI's muIreg), at most 1 so that"
    " mu(I) <= mu_2 + I is finite for every I";


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muILaws::JopForterrePouliquen::JopForterrePouliquen
(
    const dictionary& coeffs
)
:
    muILaw(coeffs),
    muS_
    (
        ektIO::getScalar
        (
            coeffs,
            "mu_s",
            dimless,
            ektIO::range::gt(0),
            "static friction coefficient [-]"
        )
    ),
    mu2_
    (
        ektIO::getScalar
        (
            coeffs,
            "mu_2",
            dimless,
            ektIO::range::gt(muS_),
            "limiting friction coefficient [-], must exceed mu_s"
        )
    ),
    I0_
    (
        ektIO::getScalar
        (
            coeffs,
            "I_0",
            dimless,
            ektIO::range::gt(0),
            "inertial number scale [-]"
        )
    ),
    muInf_
    (
        ektIO::getScalarOrDefault
        (
            coeffs,
            "mu_inf",
            dimless,
            ektIO::range::closed(0, 1),
            meaningMuInf,
            0
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muILaws::JopForterrePouliquen::evaluate
(
    const UList<scalar>& I,
    UList<scalar>& mu,
    UList<scalar>* alphaPtr,
    UList<scalar>* LPtr
) const
{
    if (alphaPtr)
    {
        undefined("the volume fraction alpha(I)");
    }
    if (LPtr)
    {
        undefined("the correlation length L(I)");
    }

    // The forms of mu(I) above: finite up to the largest double
    const scalar dmu = mu2_ - muS_;
    const scalar mI = muInf_;
    forAll(I, i)
    {
        const scalar Ii = I[i];
        mu[i] =
            (Ii < 1e150)
          ? muS_ + (dmu + mI*Ii)*Ii/(Ii + I0_)
          : muS_ + (dmu + mI*Ii)*(Ii/(Ii + I0_));
    }
}


void Foam::muILaws::JopForterrePouliquen::writeInfo(Ostream& os) const
{
    os  << typeName << ": mu_s " << muS_ << ", mu_2 " << mu2_
        << ", I_0 " << I0_;
    if (muInf_ > 0)
    {
        os  << ", mu_inf " << muInf_;
    }
}


// ************************************************************************* //
