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

#include "none.H"
#include "addToRunTimeSelectionTable.H"

#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(granularRegularisation, none, dictionary);
    addRegularisationKeywords(none, {});
}
}


const Foam::scalar Foam::granularRegularisations::none::nuLimit = 1e150;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRegularisations::none::none(const dictionary& coeffs)
:
    granularRegularisation(coeffs)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRegularisations::none::nu
(
    const UList<scalar>& tau,
    const UList<scalar>& gammaDot,
    UList<scalar>& nu,
    label& nUpper,
    label&
) const
{
    // nuLimit gammaDot overflows above gSafe: there the same test as a
    // quotient (nuLimit > 1), so that huge strain rates stay finite
    const scalar gSafe = std::numeric_limits<scalar>::max()/nuLimit;
    forAll(tau, i)
    {
        // Written as a product: tau/0 is never formed
        const scalar g = gammaDot[i];
        if ((g <= gSafe) ? (tau[i] >= nuLimit*g) : (g <= tau[i]/nuLimit))
        {
            nu[i] = nuLimit;
            ++nUpper;
        }
        else
        {
            nu[i] = tau[i]/gammaDot[i];
        }
    }
}


void Foam::granularRegularisations::none::writeCounts
(
    Ostream& os,
    const label nUpper,
    const label
) const
{
    os  << nUpper << " at nuLimit (gammaDot = 0)";
}


// ************************************************************************* //
