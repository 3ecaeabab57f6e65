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

Namespace
    Foam::ektIO

Description
    Reading and checking of ektFoam dictionary entries, with error messages
    that name the keyword, the value and the legal range.

    A scalar entry may be a plain number or a dimensioned entry with the
    expected dimensions:
    \verbatim
        d       1e-3;
        d       [0 1 0 0 0 0 0] 1e-3;
        d       d [0 1 0 0 0 0 0] 1e-3;
    \endverbatim
    Dimensions that do not match are a FatalIOError naming the keyword, the
    dimensions given and those expected.

    checkKeywords() compares the keys of a dictionary with a set of legal
    keys and fails on any other (a misspelt keyword must never be ignored),
    with "did you mean" hints for case slips, near misses (edit distance)
    and known foreign names (OpenFOAM-muI's).

    The run-time selectable parts (mu(I) laws, regularisations) register
    the keywords each of them reads in one registry, by family ("law",
    "regularisation") and type name (addKeywords, at static-initialisation
    time), so that the viscosity model knows the legal keywords without a
    switch over the types, and a type added in a user's library brings its
    own.  getSelector() reads the word that selects a type of a family.

SourceFiles
    ektDictionaryIO.C

\*---------------------------------------------------------------------------*/

#ifndef ektDictionaryIO_H
#define ektDictionaryIO_H

// ektFoam uses the dictionary API of OpenFOAM ESI v1912 and later
// (get/getOrDefault, findEntry with keyType::option, Enum, flatOutput);
// v1906 and older spell getOrDefault lookupOrDefault (deprecated since
// v1912), the OpenFOAM Foundation releases have another viscosityModel API.
#if !defined(OPENFOAM) || (OPENFOAM < 1912)
    #error "ektFoam needs OpenFOAM (ESI/openfoam.com) v1912 or newer"
#endif

#include "FlatOutput.H"
#include "dictionary.H"
#include "dimensionSet.H"
#include "HashSet.H"
#include "Enum.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ektIO
{

/*---------------------------------------------------------------------------*\
                           Class range Declaration
\*---------------------------------------------------------------------------*/

//- An interval of legal values, open or closed at either end
class range
{
    scalar lo_;
    scalar hi_;
    bool loClosed_;
    bool hiClosed_;

public:

    //- Construct from bounds and closedness
    range(scalar lo, bool loClosed, scalar hi, bool hiClosed)
    :
        lo_(lo),
        hi_(hi),
        loClosed_(loClosed),
        hiClosed_(hiClosed)
    {}

    //- (lo, inf)
    static range gt(const scalar lo);

    //- [lo, inf)
    static range ge(const scalar lo);

    //- [lo, hi]
    static range closed(const scalar lo, const scalar hi);

    //- (lo, hi)
    static range open(const scalar lo, const scalar hi);

    //- (lo, hi]
    static range leftOpen(const scalar lo, const scalar hi);

    //- True if v is finite and inside
    bool contains(const scalar v) const;

    //- The interval as text, e.g. "0 < e_n <= 1"
    string str(const word& key) const;
};


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

//- A number for messages: 10 significant digits, independent of the
//- stream precision (writePrecision of a case)
std::string num(const scalar v);

//- The entry for key (literal, this dictionary only), nullptr if absent
const entry* find(const dictionary& dict, const word& key);

//- Read a scalar (plain or dimensioned with dimensions dims);
//- FatalIOError if missing, malformed, wrongly dimensioned or out of r
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r,
    const string& meaning
);

//- As getScalar but returning deflt when the key is absent
scalar getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r,
    const string& meaning,
    const scalar deflt
);

//- Read a scalar from an entry that is known to exist
scalar readScalarEntry
(
    const dictionary& dict,
    const entry& e,
    const dimensionSet& dims,
    const range& r,
    const string& meaning
);

//- A list of words for messages: "(a b c)" (flatOutput writes "3(a b c)")
string words(const UList<word>& list);

//- The tokens of an entry as the user typed them, for messages
//- ("{...}" for a sub-dictionary)
string entryText(const entry& e);

//- The word of an entry that is known to exist: FatalIOError naming the
//- key, what was typed and what is legal when it is not one word (a
//- number, a list, a sub-dictionary, nothing): every word reader of ektFoam
//- goes through here, so none shows OpenFOAM's token error instead
word readWordEntry
(
    const dictionary& dict,
    const entry& e,
    const string& meaning,
    const string& legal
);

//- Read a word; FatalIOError naming the key if missing or not a word
word getWord(const dictionary& dict, const word& key, const string& meaning);

//- Read a word or return deflt when the key is absent (FatalIOError
//- naming the key, what was typed and legal when it is not a word)
word getWordOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const string& meaning = "a name"
);

//- Read an on/off entry (the words of OpenFOAM's Switch: on/off,
//- true/false, yes/no) or return deflt when the key is absent;
//- FatalIOError naming the key, what was typed and "legal <key> is on or
//- off" for anything else (a number such as 1, another word, a list)
bool getSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt,
    const string& meaning
);

//- Read an enumeration by name; FatalIOError naming the key, the value
//- and the legal names if it is missing (without a default) or unknown
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const string& meaning,
    const EnumType* deflt = nullptr
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        if (deflt)
        {
            return *deflt;
        }
        FatalIOErrorInFunction(dict)
            << "Missing required entry '" << key << "' (" << meaning.c_str()
            << ", one of " << flatOutput(names.sortedToc()) << ")" << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    OStringStream legal;
    legal << "legal " << key << " is one of " << flatOutput(names.sortedToc());
    const word value(readWordEntry(dict, *ePtr, meaning, legal.str()));
    if (!names.found(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (" << meaning.c_str() << ") = " << value
            << " is not legal: legal " << key << " is one of "
            << flatOutput(names.sortedToc()) << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return names.get(value);
}

//- Read the word selecting a run-time type: FatalIOError naming the key,
//- the value and the legal names if it is missing or not one of names
word getSelector
(
    const dictionary& dict,
    const word& key,
    const wordList& names,
    const string& meaning
);

//- The keywords each registered type reads, by type name, of one family
//- ("law", "regularisation"; a function-local static: safe against the
//- static-initialisation order)
HashTable<wordList>& keywordTable(const word& family);

//- The keywords type typeName of family reads (FatalError if it
//- registered none)
const wordList& registeredKeywords(const word& family, const word& typeName);

//- Registers the keywords of one type at static-initialisation time
struct addKeywords
{
    addKeywords(const word& family, const word& typeName, const wordList& keys)
    {
        keywordTable(family).set(typeName, keys);
    }
};

//- FatalIOError (listing the legal keys) if dict has keys outside legal,
//- with a "did you mean" for case slips and near misses (edit distance 1
//- for keys up to 4 letters, else 2)
void checkKeywords
(
    const dictionary& dict,
    const wordHashSet& legal,
    const string& context
);

//- The same, with known foreign keys (another code's names) and the hint
//- for each: "'mus': did you mean mu_s (law JopForterrePouliquen)?"
void checkKeywords
(
    const dictionary& dict,
    const wordHashSet& legal,
    const HashTable<string>& aliases,
    const string& context
);

//- Case-insensitive Levenshtein distance of two keywords
label editDistance(const word& a, const word& b);

//- Report an out-of-range value (FatalIOError)
void rangeError
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const string& legal,
    const string& meaning
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ektIO
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
