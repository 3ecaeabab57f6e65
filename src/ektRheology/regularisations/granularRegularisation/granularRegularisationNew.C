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

#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::wordList Foam::granularRegularisation::names()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


Foam::wordList Foam::granularRegularisation::keywords(const word& regName)
{
    wordList keys(1, keyword());
    keys.append(ektIO::registeredKeywords(keyword(), regName));
    return keys;
}


Foam::word Foam::granularRegularisation::readName(const dictionary& coeffs)
{
    return ektIO::getSelector
    (
        coeffs,
        keyword(),
        names(),
        "the regularisation of gammaDot -> 0"
    );
}


Foam::autoPtr<Foam::granularRegularisation> Foam::granularRegularisation::New
(
    const word& regName,
    const dictionary& coeffs
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regName);

    if (!cstrIter.found())
    {
        // Only reached with a name that did not come from readName()
        FatalIOErrorInFunction(coeffs)
            << "Unknown regularisation " << regName << nl << nl
            << "Valid regularisations: " << flatOutput(names()) << nl
            << exit(FatalIOError);
    }

    return autoPtr<granularRegularisation>(cstrIter()(coeffs));
}


// ************************************************************************* //
