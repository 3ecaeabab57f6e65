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
#include "ektDictionaryIO.H"
#include "ITstream.H"
#include "OStringStream.H"
#include "token.H"
#include "Switch.H"

#include <cctype>
#include <cstdio>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    std::string lower(const std::string& s)
    {
        std::string r(s);
        for (char& c : r)
        {
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        return r;
    }
}


// * * * * * * * * * * * * * * * * * range  * * * * * * * * * * * * * * * * //

Foam::ektIO::range Foam::ektIO::range::gt(const scalar lo)
{
    return range(lo, false, std::numeric_limits<double>::infinity(), false);
}


Foam::ektIO::range Foam::ektIO::range::ge(const scalar lo)
{
    return range(lo, true, std::numeric_limits<double>::infinity(), false);
}


Foam::ektIO::range Foam::ektIO::range::closed(const scalar lo, const scalar hi)
{
    return range(lo, true, hi, true);
}


Foam::ektIO::range Foam::ektIO::range::open(const scalar lo, const scalar hi)
{
    return range(lo, false, hi, false);
}


Foam::ektIO::range Foam::ektIO::range::leftOpen
(
    const scalar lo,
    const scalar hi
)
{
    return range(lo, false, hi, true);
}


bool Foam::ektIO::range::contains(const scalar v) const
{
    if (!std::isfinite(v))
    {
        return false;
    }
    const bool okLo = loClosed_ ? (v >= lo_) : (v > lo_);
    const bool okHi = hiClosed_ ? (v <= hi_) : (v < hi_);
    return okLo && okHi;
}


Foam::string Foam::ektIO::range::str(const word& key) const
{
    OStringStream os;
    const bool finiteHi = std::isfinite(hi_);
    os  << num(lo_).c_str() << (loClosed_ ? " <= " : " < ") << key;
    if (finiteHi)
    {
        os  << (hiClosed_ ? " <= " : " < ") << num(hi_).c_str();
    }
    return os.str();
}


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * //

std::string Foam::ektIO::num(const scalar v)
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.10g", v);
    return std::string(buf);
}


const Foam::entry* Foam::ektIO::find(const dictionary& dict, const word& key)
{
    return dict.findEntry(key, keyType::LITERAL);
}


void Foam::ektIO::rangeError
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const string& legal,
    const string& meaning
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' (" << meaning.c_str() << ") = " << num(value).c_str()
        << " is out of range: legal " << legal.c_str()
        << (
               value == 0
             ? " (OpenFOAM reads a number of magnitude below about 1e-300"
               " as 0: if you typed such a number, it is too small for"
               " the reader)"
             : ""
           )
        << nl
        << "    in dictionary " << dict.name() << nl
        << exit(FatalIOError);
}


Foam::scalar Foam::ektIO::readScalarEntry
(
    const dictionary& dict,
    const entry& e,
    const dimensionSet& dims,
    const range& r,
    const string& meaning
)
{
    const word& key = e.keyword();

    if (e.isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (" << meaning.c_str() << ") is a"
            << " sub-dictionary; expected a number, legal "
            << r.str(key).c_str() << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    ITstream& is = e.stream();

    token tok(is);
    if (tok.isWord() && is.nRemainingTokens())
    {
        // Optional name of a dimensioned entry: "d [0 1 0 0 0 0 0] 1e-3"
        is >> tok;
    }

    scalar mult = 1;
    if (tok == token::BEGIN_SQR)
    {
        is.putBack(tok);
        dimensionSet given(dimless);
        given.read(is, mult);
        if (given != dims)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' (" << meaning.c_str()
                << ") has dimensions " << given
                << " but must have " << dims
                << "; give a plain number in SI units or the right"
                << " dimensions" << nl
                << "    in dictionary " << dict.name() << nl
                << exit(FatalIOError);
        }
        is >> tok;
    }

    if (!tok.isNumber())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (" << meaning.c_str() << ") is not a"
            << " number: read '" << tok << "'; legal "
            << r.str(key).c_str() << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    const scalar value = mult*tok.number();

    dict.checkITstream(is, key);

    if (!r.contains(value))
    {
        rangeError(dict, key, value, r.str(key), meaning);
    }

    return value;
}


Foam::scalar Foam::ektIO::getScalar
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r,
    const string& meaning
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing required entry '" << key << "' ("
            << meaning.c_str() << ", legal " << r.str(key).c_str() << ")"
            << nl << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return readScalarEntry(dict, *ePtr, dims, r, meaning);
}


Foam::scalar Foam::ektIO::getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r,
    const string& meaning,
    const scalar deflt
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        return deflt;
    }
    return readScalarEntry(dict, *ePtr, dims, r, meaning);
}


Foam::string Foam::ektIO::words(const UList<word>& list)
{
    string s("(");
    forAll(list, i)
    {
        s += (i ? " " : "") + list[i];
    }
    return s + ")";
}


Foam::string Foam::ektIO::entryText(const entry& e)
{
    if (e.isDict())
    {
        return "{...}";
    }
    OStringStream typed;
    const ITstream& is = e.stream();
    forAll(is, ti)
    {
        typed << (ti ? " " : "") << is[ti];
    }
    return typed.str();
}


Foam::word Foam::ektIO::readWordEntry
(
    const dictionary& dict,
    const entry& e,
    const string& meaning,
    const string& legal
)
{
    // One token, a word (or a quoted string, made a word by the reader): else
    // OpenFOAM's reader would say "Wrong token type - expected word, found
    // on line 12: label 1" without naming what is legal
    bool ok = !e.isDict();
    if (ok)
    {
        const ITstream& is = e.stream();
        ok =
            is.size() == 1
         && (
                is[0].isWord()
             || is[0].isString()
            );
    }
    if (!ok)
    {
        const string typed(entryText(e));
        FatalIOErrorInFunction(dict)
            << "Entry '" << e.keyword() << "' (" << meaning.c_str() << ") = "
            << (typed.empty() ? string("(nothing)") : typed).c_str()
            << " is not legal: " << legal.c_str() << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return dict.get<word>(e.keyword(), keyType::LITERAL);
}


Foam::word Foam::ektIO::getWord
(
    const dictionary& dict,
    const word& key,
    const string& meaning
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing required entry '" << key << "' ("
            << meaning.c_str() << ")" << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return readWordEntry(dict, *ePtr, meaning, "legal " + key + " is one word");
}


Foam::word Foam::ektIO::getWordOrDefault
(
    const dictionary& dict,
    const word& key,
    const word& deflt,
    const string& meaning
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        return deflt;
    }
    return readWordEntry
    (
        dict, *ePtr, meaning, "legal " + key + " is one word (a name)"
    );
}


bool Foam::ektIO::getSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt,
    const string& meaning
)
{
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        return deflt;
    }
    const string legal("legal " + key + " is on or off");
    const word value(readWordEntry(dict, *ePtr, meaning, legal));
    const Switch sw(value, true);
    if (!sw.valid())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (" << meaning.c_str() << ") = " << value
            << " is not legal: " << legal.c_str() << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return bool(sw);
}


Foam::word Foam::ektIO::getSelector
(
    const dictionary& dict,
    const word& key,
    const wordList& names,
    const string& meaning
)
{
    // The messages of getEnum, for a list of registered names
    const wordList legal(names);
    const entry* ePtr = find(dict, key);
    if (!ePtr)
    {
        FatalIOErrorInFunction(dict)
            << "Missing required entry '" << key << "' (" << meaning.c_str()
            << ", one of " << flatOutput(legal) << ")" << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    OStringStream legalText;
    legalText << "legal " << key << " is one of " << flatOutput(legal);
    const word value(readWordEntry(dict, *ePtr, meaning, legalText.str()));
    if (!legal.found(value))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (" << meaning.c_str() << ") = " << value
            << " is not legal: legal " << key << " is one of "
            << flatOutput(legal) << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    return value;
}


Foam::HashTable<Foam::wordList>& Foam::ektIO::keywordTable(const word& family)
{
    static HashTable<HashTable<wordList>> tables;
    return tables(family);
}


const Foam::wordList& Foam::ektIO::registeredKeywords
(
    const word& family,
    const word& typeName
)
{
    const HashTable<wordList>& table = keywordTable(family);
    const auto iter = table.cfind(typeName);
    if (!iter.found())
    {
        FatalErrorInFunction
            << "The " << family << " " << typeName << " registered no"
            << " keywords (its ektIO::addKeywords line is missing)"
            << exit(FatalError);
    }
    return iter.val();
}


Foam::label Foam::ektIO::editDistance(const word& a, const word& b)
{
    // Levenshtein distance, case-insensitive, two rows
    const word la(lower(a)), lb(lower(b));
    const label n = lb.size();
    labelList prev(n + 1), cur(n + 1);
    for (label j = 0; j <= n; ++j)
    {
        prev[j] = j;
    }
    for (label i = 1; i <= label(la.size()); ++i)
    {
        cur[0] = i;
        for (label j = 1; j <= n; ++j)
        {
            const label sub = prev[j - 1] + (la[i - 1] == lb[j - 1] ? 0 : 1);
            cur[j] = min(sub, min(prev[j], cur[j - 1]) + 1);
        }
        prev.transfer(cur);
        cur.setSize(n + 1);
    }
    return prev[n];
}


void Foam::ektIO::checkKeywords
(
    const dictionary& dict,
    const wordHashSet& legal,
    const string& context
)
{
    checkKeywords(dict, legal, HashTable<string>(), context);
}


void Foam::ektIO::checkKeywords
(
    const dictionary& dict,
    const wordHashSet& legal,
    const HashTable<string>& aliases,
    const string& context
)
{
    DynamicList<word> unknown;
    for (const word& key : dict.toc())
    {
        if (!legal.found(key))
        {
            unknown.append(key);
        }
    }

    if (unknown.empty())
    {
        return;
    }

    const wordList legalSorted(legal.sortedToc());

    OStringStream hints;
    for (const word& key : unknown)
    {
        const auto alias = aliases.cfind(key);
        if (alias.found())
        {
            hints << "    '" << key << "': did you mean "
                << alias.val().c_str() << "?" << nl;
            continue;
        }
        // Case slips first, else the nearest keywords within the distance
        // allowed for the key's length (1 up to 4 letters, else 2)
        const label maxDist = (key.size() <= 4) ? 1 : 2;
        label best = maxDist + 1;
        for (const word& l : legalSorted)
        {
            const label dist =
                (lower(key) == lower(l)) ? 0 : editDistance(key, l);
            best = min(best, dist);
        }
        if (best <= maxDist)
        {
            for (const word& l : legalSorted)
            {
                const label dist =
                    (lower(key) == lower(l)) ? 0 : editDistance(key, l);
                if (dist == best)
                {
                    hints << "    '" << key << "': did you mean '" << l
                        << "'?" << nl;
                }
            }
        }
    }

    FatalIOErrorInFunction(dict)
        << "Unknown keyword(s) " << flatOutput(unknown) << " in dictionary "
        << dict.name() << " (" << context.c_str() << ")." << nl
        << hints.str().c_str()
        << "Legal keywords here: " << flatOutput(legalSorted) << nl
        << exit(FatalIOError);
}


// ************************************************************************* //
