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

#include "muILaw.H"
#include "ektTheory.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(muILaw, 0);
    defineRunTimeSelectionTable(muILaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muILaw::muILaw(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muILaw::undefined(const char* what) const
{
    FatalErrorInFunction
        << "The mu(I) law " << lawName() << " does not define " << what
        << exit(FatalError);
}


Foam::scalar Foam::muILaw::alpha(const scalar) const
{
    undefined("the volume fraction alpha(I)");
    return 0;
}


Foam::scalar Foam::muILaw::correlationLength(const scalar) const
{
    undefined("the correlation length L(I)");
    return 0;
}


Foam::scalar Foam::muILaw::dalphadlnI(const scalar) const
{
    undefined("the volume fraction alpha(I)");
    return 0;
}


void Foam::muILaw::evaluate
(
    const UList<scalar>& I,
    UList<scalar>& mu,
    UList<scalar>* alphaPtr,
    UList<scalar>* LPtr
) const
{
    forAll(I, i)
    {
        mu[i] = this->mu(I[i]);
    }
    if (alphaPtr)
    {
        UList<scalar>& a = *alphaPtr;
        forAll(I, i)
        {
            a[i] = this->alpha(I[i]);
        }
    }
    if (LPtr)
    {
        UList<scalar>& L = *LPtr;
        forAll(I, i)
        {
            L[i] = this->correlationLength(I[i]);
        }
    }
}


void Foam::muILaw::countOutOfRange
(
    const UList<scalar>&,
    label& nBelow,
    label& nAbove
) const
{
    nBelow = 0;
    nAbove = 0;
}


Foam::scalar Foam::muILaw::wellPosedSearchEnd() const
{
    const ektTheory* t = theory();
    return t ? t->I_freeze() : 0;
}


// ************************************************************************* //
