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

#include "FlatOutput.H"
#include "muILaw.H"
#include "ektDictionaryIO.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::wordList Foam::muILaw::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


const Foam::wordList& Foam::muILaw::keywords(const word& lawName)
{
    return ektIO::registeredKeywords(keyword(), lawName);
}


Foam::word Foam::muILaw::readName(const dictionary& coeffs)
{
    OStringStream meaning;
    meaning << "the mu(I) curve, one of " << flatOutput(names());

    const word lawName(ektIO::getWord(coeffs, keyword(), meaning.str()));

    if (!dictionaryConstructorTablePtr_->found(lawName))
    {
        FatalIOErrorInFunction(coeffs)
            << "Unknown law " << lawName << " (entry 'law')" << nl << nl
            << "Valid laws: " << flatOutput(names()) << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    return lawName;
}


Foam::autoPtr<Foam::muILaw> Foam::muILaw::New
(
    const word& lawName,
    const dictionary& coeffs
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(lawName);

    if (!cstrIter.found())
    {
        // Only reached with a name that did not come from readName()
        FatalIOErrorInFunction(coeffs)
            << "Unknown law " << lawName << nl << nl
            << "Valid laws: " << flatOutput(names()) << nl
            << exit(FatalIOError);
    }

    return autoPtr<muILaw>(cstrIter()(coeffs));
}


Foam::autoPtr<Foam::muILaw> Foam::muILaw::New(const dictionary& coeffs)
{
    return New(readName(coeffs), coeffs);
}


// ************************************************************************* //
