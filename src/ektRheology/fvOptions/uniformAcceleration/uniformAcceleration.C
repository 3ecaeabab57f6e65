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

#include "uniformAcceleration.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(uniformAcceleration, 0);
    addToRunTimeSelectionTable(option, uniformAcceleration, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::uniformAcceleration::uniformAcceleration
(
    const word& sourceName,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(sourceName, modelType, dict, mesh),
    a_("acceleration", dimAcceleration, Zero)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::uniformAcceleration::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += a_;
}


void Foam::fv::uniformAcceleration::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho*a_;
}


bool Foam::fv::uniformAcceleration::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }
    const dictionary& coeffs = coeffs_;
    if (!coeffs.found("acceleration", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs)
            << "fvOption " << name_ << " (type " << typeName << "): entry"
            << " 'acceleration' is missing; legal: a vector [m/s2], e.g."
            << " acceleration (4.146 0 0); for g sin(theta) along x" << nl
            << exit(FatalIOError);
    }
    const vector a(coeffs.get<vector>("acceleration", keyType::LITERAL));
    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (!std::isfinite(a[i]))
        {
            FatalIOErrorInFunction(coeffs)
                << "fvOption " << name_ << " (type " << typeName << "): entry"
                << " 'acceleration' = " << a << " is not finite; legal: a"
                << " vector of finite components [m/s2]" << nl
                << exit(FatalIOError);
        }
    }
    a_.value() = a;

    fieldNames_ = coeffs.lookupOrDefault<wordList>("fields", wordList({"U"}));
    applied_.setSize(fieldNames_.size(), false);
    return true;
}


// ************************************************************************* //
