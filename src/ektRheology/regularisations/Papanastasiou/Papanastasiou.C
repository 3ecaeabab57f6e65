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

#include "Papanastasiou.H"
#include "dimensionSets.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{
    defineTypeNameAndDebug(Papanastasiou, 0);
    addToRunTimeSelectionTable(granularRegularisation, Papanastasiou, dictionary);
    addRegularisationKeywords(Papanastasiou, {"m"});
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRegularisations::Papanastasiou::Papanastasiou(const dictionary& coeffs)
:
    granularRegularisation(coeffs),
    m_
    (
        ektIO::getScalar
        (
            coeffs,
            "m",
            dimTime,
            ektIO::range::gt(0),
            "time scale of regularisation Papanastasiou [s]"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRegularisations::Papanastasiou::nu
(
    const UList<scalar>& tau,
    const UList<scalar>& gammaDot,
    UList<scalar>& nu,
    label&,
    label&
) const
{
    forAll(tau, i)
    {
        const scalar z = m_*gammaDot[i];
        const scalar factor = (z > 1e-8) ? -std::expm1(-z)/z : 1 - 0.5*z;
        nu[i] = tau[i]*m_*factor;
    }
}


void Foam::granularRegularisations::Papanastasiou::writeInfo(Ostream& os) const
{
    granularRegularisation::writeInfo(os);
    os  << " (m " << m_ << " s)";
}


// ************************************************************************* //
