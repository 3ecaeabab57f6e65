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

\*---------------------------------------------------------------------------*/

#include "tableFile.H"
#include "EKTdirect.H"
#include "ektDictionaryIO.H"
#include "addToRunTimeSelectionTable.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "stringOps.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{
    defineTypeNameAndDebug(tableFile, 0);
    addToRunTimeSelectionTable(muILaw, tableFile, dictionary);
    addMuILawKeywords(tableFile, {"file", "e_n", "mu_p"});
}
}


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::label Foam::muILaws::tableFile::formatRevision = 1;

const Foam::word Foam::muILaws::tableFile::interpolation("cubicHermiteLnI");


Foam::wordList Foam::muILaws::tableFile::tableLaws()
{
    return wordList({"EKT", "user"});
}


Foam::wordList Foam::muILaws::tableFile::abovePolicies()
{
    return wordList({"clamp"});
}


Foam::wordList Foam::muILaws::tableFile::headerKeywords()
{
    return wordList
    ({
        "formatRevision", "interpolation", "law", "tolerance", "belowRange",
        "aboveRange", "I_min", "I_max", "nNodes", "mu_s", "alpha_s",
        "nSegments"
    });
}


Foam::wordList Foam::muILaws::tableFile::optionalKeywords()
{
    return wordList({"e_n", "mu_p", "hasAlpha"});
}


Foam::wordList Foam::muILaws::tableFile::ignoredKeywords()
{
    return wordList({"generator", "source", "nu_s", "certifiedError"});
}


Foam::wordList Foam::muILaws::tableFile::segmentKeywords()
{
    return wordList({"sStart", "sEnd", "mu", "dmu", "alpha", "dalpha"});
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- A required entry of the table file, or a FatalIOError naming it
    const entry& tableEntry
    (
        const dictionary& dict,
        const word& key,
        const fileName& file
    )
    {
        const entry* ePtr = dict.findEntry(key, keyType::LITERAL);
        if (!ePtr)
        {
            FatalIOErrorInFunction(dict)
                << "Table file " << file << ": entry '" << key
                << "' is missing (truncated or edited? regenerate it with"
                << " `ektfoam table`)" << nl << exit(FatalIOError);
        }
        return *ePtr;
    }

    scalar tableScalar
    (
        const dictionary& dict,
        const word& key,
        const fileName& file
    )
    {
        tableEntry(dict, key, file);
        const scalar v = dict.get<scalar>(key, keyType::LITERAL);
        if (!std::isfinite(v))
        {
            FatalIOErrorInFunction(dict)
                << "Table file " << file << ": entry '" << key << "' = " << v
                << " is not a finite number" << nl << exit(FatalIOError);
        }
        return v;
    }

    //- A list of the table, checked finite and of the expected size
    scalarList tableList
    (
        const dictionary& seg,
        const word& key,
        const label size,
        const fileName& file
    )
    {
        tableEntry(seg, key, file);
        scalarList v(seg.get<scalarList>(key, keyType::LITERAL));
        if (size >= 0 && v.size() != size)
        {
            FatalIOErrorInFunction(seg)
                << "Table file " << file << ": " << seg.dictName() << " list '"
                << key << "' has " << v.size() << " values, the other lists "
                << size << " (truncated or edited?)" << nl
                << exit(FatalIOError);
        }
        forAll(v, i)
        {
            if (!std::isfinite(v[i]))
            {
                FatalIOErrorInFunction(seg)
                    << "Table file " << file << ": " << seg.dictName() << " "
                    << key << "[" << i << "] = " << v[i]
                    << " is not a finite number" << nl << exit(FatalIOError);
            }
        }
        return v;
    }

    inline scalar relErr(const scalar a, const scalar b)
    {
        return std::abs(a - b)/std::abs(b);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::muILaws::tableFile::locate(const dictionary& coeffs)
{
    const word key("file");
    if (!ektIO::find(coeffs, key))
    {
        FatalIOErrorInFunction(coeffs)
            << "Missing required entry 'file' (the table file written by"
            << " `ektfoam table`, e.g. file \"<constant>/ektTable\";)" << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    // Case-relative unless absolute; <constant> etc. expanded
    fileName file(coeffs.get<fileName>(key, keyType::LITERAL));
    file.expand();
    if (!file.isAbsolute())
    {
        const fileName caseDir(getEnv("FOAM_CASE"));
        file = (caseDir.empty() ? cwd() : caseDir)/file;
    }
    if (isDir(file))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'file' = " << file << " is a directory, not a table"
            << " file: name the file itself (e.g. "
            << file/"ektTable" << "), written by: ektfoam table --e-n E"
            << " --mu-p M --output <file>" << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'file' = " << file << ": no such table file."
            << " Write one with: ektfoam table --e-n E --mu-p M"
            << " --tolerance T --output " << file << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    return file;
}


void Foam::muILaws::tableFile::readHeader(const dictionary& tab)
{
    const label rev = tab.get<label>
    (
        tableEntry(tab, "formatRevision", file_).keyword(), keyType::LITERAL
    );
    if (rev != formatRevision)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": formatRevision " << rev
            << ", this library reads revision " << formatRevision
            << " (regenerate the table with this version's `ektfoam table`)"
            << nl << exit(FatalIOError);
    }
    tableEntry(tab, "interpolation", file_);
    const word interp(tab.get<word>("interpolation", keyType::LITERAL));
    if (interp != interpolation)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": interpolation " << interp
            << " is not " << interpolation << nl << exit(FatalIOError);
    }

    tableEntry(tab, "law", file_);
    tableLaw_ = tab.get<word>("law", keyType::LITERAL);
    if (!tableLaws().found(tableLaw_))
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": law " << tableLaw_
            << " is not legal: EKT or user" << nl << exit(FatalIOError);
    }
    tolerance_ = tableScalar(tab, "tolerance", file_);
    hasAlpha_ = tab.getOrDefault<bool>("hasAlpha", true, keyType::LITERAL);
}


void Foam::muILaws::tableFile::checkMaterial
(
    const dictionary& coeffs,
    const dictionary& tab
)
{
    if (tableLaw_ == "EKT")
    {
        if (!theory_.valid())
        {
            // e_n and mu_p are required: readTheory names the missing one
            theory_.reset(new ektTheory(EKTdirect::readTheory(coeffs)));
        }
        const scalar caseValues[2] = {theory_->e_n(), theory_->mu_p()};
        const char* names[2] = {"e_n", "mu_p"};
        for (label k = 0; k < 2; ++k)
        {
            const scalar v = tableScalar(tab, names[k], file_);
            if (v != caseValues[k])
            {
                FatalIOErrorInFunction(coeffs)
                    << "Table file " << file_ << " was made for " << names[k]
                    << " = " << ektIO::num(v).c_str() << ", but the case has "
                    << names[k] << " = " << ektIO::num(caseValues[k]).c_str()
                    << ": regenerate the table for the case's grains"
                    << " (ektfoam table --e-n ... --mu-p ...)" << nl
                    << "    in dictionary " << coeffs.name() << nl
                    << exit(FatalIOError);
            }
        }
        return;
    }

    for (const word k : {"e_n", "mu_p"})
    {
        if (ektIO::find(coeffs, k))
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry '" << k << "' is not used: table file " << file_
                << " holds a user curve (law user), not an EKT curve"
                << nl << "    in dictionary " << coeffs.name() << nl
                << exit(FatalIOError);
        }
    }
}


Foam::logHermiteTable::belowPolicy
Foam::muILaws::tableFile::readPolicies(const dictionary& tab) const
{
    const word below(tab.get<word>
    (
        tableEntry(tab, "belowRange", file_).keyword(), keyType::LITERAL
    ));
    if (!logHermiteTable::belowPolicyNames.found(below))
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": belowRange " << below
            << " is not one of "
            << flatOutput(logHermiteTable::belowPolicyNames.sortedToc())
            << nl << exit(FatalIOError);
    }
    const word above(tab.get<word>
    (
        tableEntry(tab, "aboveRange", file_).keyword(), keyType::LITERAL
    ));
    if (!abovePolicies().found(above))
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": aboveRange " << above
            << " is not legal: clamp" << nl << exit(FatalIOError);
    }
    return logHermiteTable::belowPolicyNames.get(below);
}


Foam::logHermiteTable::segment Foam::muILaws::tableFile::readSegment
(
    const dictionary& sd
) const
{
    const word& name = sd.dictName();
    const scalar s0 = tableScalar(sd, "sStart", file_);
    const scalar s1 = tableScalar(sd, "sEnd", file_);
    if (!(s1 > s0))
    {
        FatalIOErrorInFunction(sd)
            << "Table file " << file_ << ": " << name << " axis sStart "
            << s0 << " to sEnd " << s1 << " must increase" << nl
            << exit(FatalIOError);
    }
    const scalarList mu(tableList(sd, "mu", -1, file_));
    const label n = mu.size();
    const scalarList dmu(tableList(sd, "dmu", n, file_));
    const scalarList alpha(tableList(sd, "alpha", n, file_));
    const scalarList dalpha(tableList(sd, "dalpha", n, file_));
    if (n < 2)
    {
        FatalIOErrorInFunction(sd)
            << "Table file " << file_ << ": " << name << " needs at least"
            << " 2 nodes, has " << n << nl << exit(FatalIOError);
    }
    List<logHermiteTable::node> nodes(n);
    forAll(nodes, i)
    {
        // A curve that is not monotone is not a mu(I) curve
        if (!(mu[i] > 0) || (i && mu[i] < mu[i - 1]))
        {
            FatalIOErrorInFunction(sd)
                << "Table file " << file_ << ": " << name << " mu[" << i
                << "] = " << mu[i] << ": mu must be > 0 and"
                << " non-decreasing in I" << nl << exit(FatalIOError);
        }
        if (hasAlpha_ && i && alpha[i] > alpha[i - 1])
        {
            FatalIOErrorInFunction(sd)
                << "Table file " << file_ << ": " << name << " alpha["
                << i << "] = " << alpha[i] << ": alpha must be"
                << " non-increasing in I" << nl << exit(FatalIOError);
        }
        nodes[i].mu = mu[i];
        nodes[i].dmu = dmu[i];
        nodes[i].alpha = alpha[i];
        nodes[i].dalpha = dalpha[i];
    }
    return logHermiteTable::segment(s0, s1, nodes);
}


Foam::List<Foam::logHermiteTable::segment>
Foam::muILaws::tableFile::readSegments(const dictionary& tab) const
{
    const label nSeg = tab.get<label>
    (
        tableEntry(tab, "nSegments", file_).keyword(), keyType::LITERAL
    );
    if (nSeg < 1 || nSeg > 3)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": nSegments = " << nSeg
            << ", legal 1 <= nSegments <= 3" << nl << exit(FatalIOError);
    }
    List<logHermiteTable::segment> segments(nSeg);
    label nNodes = 1;
    for (label k = 0; k < nSeg; ++k)
    {
        const word name("segment" + Foam::name(k));
        tableEntry(tab, name, file_);
        const dictionary& sd = tab.subDict(name);
        segments[k] = readSegment(sd);
        const logHermiteTable::segment& sg = segments[k];
        if (k)
        {
            // Segments share their end nodes
            const logHermiteTable::segment& prev = segments[k - 1];
            if
            (
                prev.s1 != sg.s0
             || prev.nodes.last().mu != sg.nodes.first().mu
             || prev.nodes.last().alpha != sg.nodes.first().alpha
            )
            {
                FatalIOErrorInFunction(sd)
                    << "Table file " << file_ << ": " << name
                    << " does not continue segment" << k - 1
                    << " (axis or values jump)" << nl << exit(FatalIOError);
            }
        }
        nNodes += sg.n;
    }
    const label nNodesFile = tab.get<label>
    (
        tableEntry(tab, "nNodes", file_).keyword(), keyType::LITERAL
    );
    if (nNodesFile != nNodes)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": nNodes = " << nNodesFile
            << " but the segments hold " << nNodes << " nodes (truncated?)"
            << nl << exit(FatalIOError);
    }
    return segments;
}


void Foam::muILaws::tableFile::checkRange
(
    const dictionary& tab,
    const List<logHermiteTable::segment>& segments,
    scalar& muS,
    scalar& alphaS
) const
{
    const scalar Imin = std::exp(segments.first().s0);
    const scalar Imax = std::exp(segments.last().s1);
    const scalar ImaxFile = tableScalar(tab, "I_max", file_);
    const scalar IminFile = tableScalar(tab, "I_min", file_);
    if (relErr(IminFile, Imin) > 1e-12 || relErr(ImaxFile, Imax) > 1e-12)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": I_min " << IminFile << ", I_max "
            << ImaxFile << " do not match the axis (" << Imin << ", " << Imax
            << ")" << nl << exit(FatalIOError);
    }
    muS = tableScalar(tab, "mu_s", file_);
    alphaS = tableScalar(tab, "alpha_s", file_);
    if (!(muS > 0) || !(alphaS > 0) || muS > segments.first().nodes[0].mu)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": mu_s = " << muS << ", alpha_s = "
            << alphaS << " must be > 0 with mu_s <= mu(I_min)" << nl
            << exit(FatalIOError);
    }
}


void Foam::muILaws::tableFile::certify
(
    const dictionary& tab,
    List<logHermiteTable::segment>& segments,
    const scalar muS,
    const scalar alphaS
) const
{
    const ektTheory& th = theory_();
    if (relErr(muS, th.mu_s()) > 1e-12 || relErr(alphaS, th.nu_s()) > 1e-12)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": mu_s " << muS << ", alpha_s "
            << alphaS << " are not the theory's (" << th.mu_s() << ", "
            << th.nu_s() << ") for the case's e_n, mu_p: edited?" << nl
            << exit(FatalIOError);
    }
    scalar eMuMax = 0;
    scalar eAlphaMax = 0;
    forAll(segments, k)
    {
        logHermiteTable::segment& sg = segments[k];
        scalar eMu = 0;
        scalar eAlpha = 0;
        for (label i = 0; i <= sg.n; ++i)
        {
            const scalar s = (i == sg.n) ? sg.s1 : sg.s0 + i*sg.h;
            const ektTheory::state st(th.evaluate(std::exp(s)));
            if
            (
                relErr(sg.nodes[i].mu, st.mu) > 1e-12
             || relErr(sg.nodes[i].alpha, st.alpha) > 1e-12
            )
            {
                FatalIOErrorInFunction(tab)
                    << "Table file " << file_ << ": segment" << k
                    << " node " << i << " (I = " << std::exp(s)
                    << ") has mu " << sg.nodes[i].mu << ", alpha "
                    << sg.nodes[i].alpha << "; the theory gives "
                    << st.mu << ", " << st.alpha << ": edited?" << nl
                    << exit(FatalIOError);
            }
            if (i == sg.n)
            {
                break;
            }
            for (label j = 1; j <= logHermiteTable::nCheckPoints; ++j)
            {
                const scalar sj = logHermiteTable::checkPoint(sg, i, j);
                const ektTheory::state sc(th.evaluate(std::exp(sj)));
                scalar m, a;
                logHermiteTable::interpolate(sg, sj, m, &a);
                eMu = max(eMu, relErr(m, sc.mu));
                eAlpha = max(eAlpha, relErr(a, sc.alpha));
            }
        }
        // The errors measured here, not those the file claims
        sg.errMu = eMu;
        sg.errAlpha = eAlpha;
        eMuMax = max(eMuMax, eMu);
        eAlphaMax = max(eAlphaMax, eAlpha);
    }
    if (eMuMax > tolerance_ || eAlphaMax > tolerance_)
    {
        FatalIOErrorInFunction(tab)
            << "Table file " << file_ << ": re-measured max relative error"
            << " mu " << eMuMax << ", alpha " << eAlphaMax << " exceeds its"
            << " tolerance " << tolerance_ << " (slopes edited?)" << nl
            << exit(FatalIOError);
    }
}


void Foam::muILaws::tableFile::load(const dictionary& coeffs)
{
    // The case's material first: a set the theory rejects fails here,
    // whatever the file
    if (ektIO::find(coeffs, "e_n") || ektIO::find(coeffs, "mu_p"))
    {
        theory_.reset(new ektTheory(EKTdirect::readTheory(coeffs)));
    }

    file_ = locate(coeffs);
    IFstream is(file_);
    const dictionary tab(is);

    readHeader(tab);
    checkMaterial(coeffs, tab);
    const logHermiteTable::belowPolicy below = readPolicies(tab);
    List<logHermiteTable::segment> segments(readSegments(tab));
    scalar muS = 0, alphaS = 0;
    checkRange(tab, segments, muS, alphaS);

    // An EKT table must be the theory's: nodes exact, error within tolerance
    if (theory_.valid())
    {
        certify(tab, segments, muS, alphaS);
    }

    table_ = logHermiteTable
    (
        segments,
        std::exp(segments.first().s0),
        std::exp(segments.last().s1),
        below,
        muS,
        alphaS
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muILaws::tableFile::tableFile(const dictionary& coeffs)
:
    tabulatedMuILaw(coeffs),
    file_(),
    tableLaw_(),
    tolerance_(0)
{
    load(coeffs);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muILaws::tableFile::writeInfo(Ostream& os) const
{
    os  << typeName << ": " << file_ << " (law " << tableLaw_;
    if (theory_.valid())
    {
        os  << ", e_n " << theory_->e_n() << ", mu_p " << theory_->mu_p();
    }
    os  << "), tolerance " << tolerance_
        << ", I in [" << table_.Imin() << ", " << table_.Imax() << "]"
        << ", belowRange "
        << logHermiteTable::belowPolicyNames[table_.below()]
        << ", " << table_.nNodes() << " nodes in " << table_.segments().size()
        << " segments";
    if (theory_.valid())
    {
        os  << ", re-measured max relative error mu " << table_.errMu()
            << " alpha " << table_.errAlpha();
    }
}


// ************************************************************************* //
