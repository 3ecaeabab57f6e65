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

#include "cap.H"
#include "dimensionSets.H"
#include "addToRunTimeSelectionTable.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{
    defineTypeNameAndDebug(cap, 0);
    addToRunTimeSelectionTable(granularRegularisation, cap, dictionary);
    addRegularisationKeywords(cap, {"nuMax", "nuMin"});
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRegularisations::cap::cap(const dictionary& coeffs)
:
    granularRegularisation(coeffs),
    nuMin_
    (
        ektIO::getScalar
        (
            coeffs,
            "nuMin",
            dimViscosity,
            ektIO::range::gt(0),
            "viscosity floor of regularisation cap [m2/s]"
        )
    ),
    nuMax_
    (
        ektIO::getScalar
        (
            coeffs,
            "nuMax",
            dimViscosity,
            ektIO::range::gt(nuMin_),
            "viscosity cap of regularisation cap [m2/s], must exceed nuMin"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRegularisations::cap::nu
(
    const UList<scalar>& tau,
    const UList<scalar>& gammaDot,
    UList<scalar>& nu,
    label& nUpper,
    label& nLower
) const
{
    // nuMax gammaDot overflows above gSafe (nuMax > 1): there the same test
    // as a quotient, so that huge strain rates stay finite
    const scalar big = std::numeric_limits<scalar>::max();
    const scalar gSafe = (nuMax_ > 1) ? big/nuMax_ : big;
    forAll(tau, i)
    {
        // The cap is tested as a product: no tau/0 where gammaDot = 0
        const scalar g = gammaDot[i];
        if ((g <= gSafe) ? (tau[i] >= nuMax_*g) : (g <= tau[i]/nuMax_))
        {
            nu[i] = nuMax_;
            ++nUpper;
        }
        else
        {
            const scalar v = tau[i]/gammaDot[i];
            if (v <= nuMin_)
            {
                nu[i] = nuMin_;
                ++nLower;
            }
            else
            {
                nu[i] = v;
            }
        }
    }
}


void Foam::granularRegularisations::cap::writeInfo(Ostream& os) const
{
    granularRegularisation::writeInfo(os);
    os  << " (nuMin " << nuMin_ << ", nuMax " << nuMax_ << " m2/s)";
}


void Foam::granularRegularisations::cap::writeCounts
(
    Ostream& os,
    const label nUpper,
    const label nLower
) const
{
    os  << nUpper << " at nuMax, " << nLower << " at nuMin";
}


// ************************************************************************* //
