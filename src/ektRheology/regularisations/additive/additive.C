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

#include "additive.H"
#include "dimensionSets.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{
    defineTypeNameAndDebug(additive, 0);
    addToRunTimeSelectionTable(granularRegularisation, additive, dictionary);
    addRegularisationKeywords(additive, {"delta"});
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRegularisations::additive::additive(const dictionary& coeffs)
:
    granularRegularisation(coeffs),
    delta_
    (
        ektIO::getScalar
        (
            coeffs,
            "delta",
            dimensionSet(0, 0, -1, 0, 0),
            ektIO::range::gt(0),
            "strain-rate scale of regularisation additive [1/s]"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRegularisations::additive::nu
(
    const UList<scalar>& tau,
    const UList<scalar>& gammaDot,
    UList<scalar>& nu,
    label&,
    label&
) const
{
    // (gammaDot^2 + delta^2)^1/2 with std::hypot where a square would
    // overflow (above 1e150), tau/q held at the largest double (q < 1 and a
    // stress near the largest double): finite for every finite input
    const scalar big = std::numeric_limits<scalar>::max();
    const bool smallDelta = delta_ < 1e150;
    const scalar d2 = smallDelta ? delta_*delta_ : 0;
    forAll(tau, i)
    {
        const scalar g = gammaDot[i];
        const scalar q =
            (smallDelta && g < 1e150)
          ? std::sqrt(g*g + d2)
          : std::hypot(g, delta_);
        nu[i] = (q >= 1 || tau[i] <= big*q) ? tau[i]/q : big;
    }
}


void Foam::granularRegularisations::additive::writeInfo(Ostream& os) const
{
    granularRegularisation::writeInfo(os);
    os  << " (delta " << delta_ << " 1/s)";
}


// ************************************************************************* //
