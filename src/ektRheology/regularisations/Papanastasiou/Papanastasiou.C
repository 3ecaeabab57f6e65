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
#include <limits>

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
    // m gammaDot held below the largest double (exp(-z) is 0 long before);
    // tau m factor held at the largest double (a stress near it, e.g. the
    // high-I term of JopForterrePouliquen at huge I, with m > 1)
    const scalar big = std::numeric_limits<scalar>::max();
    const scalar safe = (m_ > 1) ? big/m_ : big;
    forAll(tau, i)
    {
        const scalar g = gammaDot[i];
        const scalar z = (g <= safe) ? m_*g : big;
        const scalar factor = (z > 1e-8) ? -std::expm1(-z)/z : 1 - 0.5*z;
        if (tau[i] <= safe)
        {
            nu[i] = tau[i]*m_*factor;       // as always, bit for bit
        }
        else
        {
            const scalar mf = m_*factor;    // ~ 1/gammaDot where z is large
            nu[i] = (mf <= 1 || tau[i] <= big/mf) ? tau[i]*mf : big;
        }
    }
}


void Foam::granularRegularisations::Papanastasiou::writeInfo(Ostream& os) const
{
    granularRegularisation::writeInfo(os);
    os  << " (m " << m_ << " s)";
}


// ************************************************************************* //
