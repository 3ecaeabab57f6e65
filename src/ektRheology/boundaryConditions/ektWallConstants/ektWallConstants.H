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

Description
    What the Johnson-Jackson wall conditions of granularEKT share: the
    constants the model registers (dictionary granularEKTConstants: c1, c4,
    K, d, nu_s), the patch values of its volume fraction (nuEKT) and
    stress ratio (muEKT), and the reading of specularity, restitution and
    nu_max with range checks.

SourceFiles
    ektWallConstants.C

\*---------------------------------------------------------------------------*/

#ifndef ektWallConstants_H
#define ektWallConstants_H

#include "fvPatchField.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ektWall
{

//- Johnson-Jackson coefficients of a patch
struct coefficients
{
    //- Specularity phi' (0, 1]
    scalar specularity;
    //- Wall restitution e_w [0, 1] (unused by the slip condition)
    scalar restitution;
    //- nu_max of the wall g0; <= 0: the material's nu_s
    scalar nuMax;
};

//- Read and check the coefficients (restitution only if withRestitution);
//- the patch dictionary may hold only what the condition reads (type,
//- patchType, value, the coefficients and the condition's own extra
//- keywords, e.g. refValue): any other entry, a misspelling or restitution
//- on the slip condition, is a FatalIOError naming it and the legal ones
coefficients read
(
    const dictionary& dict,
    const word& patchType,
    const bool withRestitution,
    const wordList& extraKeys = wordList()
);

//- Write them (every entry read: specularity, restitution if
//- withRestitution, nu_max if given)
void write(Ostream& os, const coefficients& c, const bool withRestitution);

//- FatalError when the slip condition of U and the energy-flux condition
//- of Theta on the same patch have different specularity or nu_max (nuS:
//- the material's, the default of nu_max)
void checkPair
(
    const word& patchName,
    const word& UName,
    const coefficients& slip,
    const word& ThetaName,
    const coefficients& flux,
    const scalar nuS
);

//- The model's constants; false before the model exists (FatalError if
//- the time loop already runs)
bool constants
(
    const fvPatch& p,
    const word& patchType,
    scalar& c1,
    scalar& c4,
    scalar& K,
    scalar& d,
    scalar& nuS
);

} // End namespace ektWall
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
