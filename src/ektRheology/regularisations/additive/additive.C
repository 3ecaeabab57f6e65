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
    const scalar d2 = delta_*delta_;
    forAll(tau, i)
    {
        nu[i] = tau[i]/std::sqrt(gammaDot[i]*gammaDot[i] + d2);
    }
}


void Foam::granularRegularisations::additive::writeInfo(Ostream& os) const
{
    granularRegularisation::writeInfo(os);
    os  << " (delta " << delta_ << " 1/s)";
}


// ************************************************************************* //
