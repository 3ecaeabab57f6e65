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

#include "ektWallConstants.H"
#include "ektDictionaryIO.H"
#include "IOdictionary.H"
#include "fvPatch.H"
#include "fvMesh.H"
#include "Time.H"
#include "volFields.H"
#include "OStringStream.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::ektWall::coefficients Foam::ektWall::read
(
    const dictionary& dict,
    const word& patchType,
    const bool withRestitution,
    const wordList& extraKeys
)
{
    // Every entry is one the condition reads (and writes back): a
    // misspelling would otherwise be dropped silently, the default used
    wordHashSet legal({"type", "patchType", "value", "specularity", "nu_max"});
    if (withRestitution)
    {
        legal.insert("restitution");
    }
    legal.insert(extraKeys);
    if (!withRestitution && ektIO::find(dict, "restitution"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'restitution' of boundary condition " << patchType
            << " would not be applied: the slip condition has no wall"
            << " restitution (Johnson & Jackson's slip stress depends on"
            << " specularity and nu_max only); e_w belongs to"
            << " JohnsonJacksonEKTTheta on this patch of Theta. Legal keywords"
            << " here: " << ektIO::words(legal.sortedToc()).c_str() << nl
            << "    in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
    ektIO::checkKeywords(dict, legal, "boundary condition " + patchType);

    coefficients c;
    c.specularity = ektIO::getScalar
    (
        dict, "specularity", dimless, ektIO::range::leftOpen(0, 1),
        patchType + ": specularity coefficient phi' [-]"
    );
    c.restitution =
        withRestitution
      ? ektIO::getScalar
        (
            dict, "restitution", dimless, ektIO::range::closed(0, 1),
            patchType + ": particle-wall restitution e_w [-]"
        )
      : 0;
    c.nuMax = -1;
    if (ektIO::find(dict, "nu_max"))
    {
        c.nuMax = ektIO::getScalar
        (
            dict, "nu_max", dimless, ektIO::range::open(0.4, 0.64),
            patchType + ": packing of the wall's g0 (default: the"
            " material's nu_s) [-]"
        );
    }
    return c;
}


void Foam::ektWall::write
(
    Ostream& os,
    const coefficients& c,
    const bool withRestitution
)
{
    os.writeEntry("specularity", c.specularity);
    if (withRestitution)
    {
        os.writeEntry("restitution", c.restitution);
    }
    if (c.nuMax > 0)
    {
        os.writeEntry("nu_max", c.nuMax);
    }
}


void Foam::ektWall::checkPair
(
    const word& patchName,
    const word& UName,
    const coefficients& slip,
    const word& ThetaName,
    const coefficients& flux,
    const scalar nuS
)
{
    auto same = [](const scalar a, const scalar b)
    {
        return std::abs(a - b) <= 1e-12*max(std::abs(a), std::abs(b));
    };
    auto nuMaxText = [&](const coefficients& c)
    {
        return
            c.nuMax > 0
          ? "nu_max " + ektIO::num(c.nuMax)
          : "no nu_max (the material's nu_s = " + ektIO::num(nuS) + ")";
    };
    const scalar nuU = slip.nuMax > 0 ? slip.nuMax : nuS;
    const scalar nuT = flux.nuMax > 0 ? flux.nuMax : nuS;
    OStringStream what;
    if (!same(slip.specularity, flux.specularity))
    {
        what<< "specularity " << ektIO::num(slip.specularity).c_str()
            << " on " << UName << " and "
            << ektIO::num(flux.specularity).c_str() << " on " << ThetaName;
    }
    if (!same(nuU, nuT))
    {
        what<< (what.str().empty() ? "" : "; ") << nuMaxText(slip).c_str()
            << " on " << UName << " and " << nuMaxText(flux).c_str()
            << " on " << ThetaName;
    }
    if (!what.str().empty())
    {
        FatalErrorInFunction
            << "Patch " << patchName << ": JohnsonJacksonEKTSlip on "
            << UName << " and JohnsonJacksonEKTTheta on " << ThetaName
            << " describe one wall with two collision models: "
            << what.str().c_str() << "; legal: the same specularity and"
            << " nu_max in both (the slip stress and the energy flux are"
            << " Johnson & Jackson's for one wall)" << nl
            << exit(FatalError);
    }
}


bool Foam::ektWall::constants
(
    const fvPatch& p,
    const word& patchType,
    scalar& c1,
    scalar& c4,
    scalar& K,
    scalar& d,
    scalar& nuS
)
{
    const objectRegistry& db = p.boundaryMesh().mesh();
    const IOdictionary* kPtr =
        db.findObject<IOdictionary>("granularEKTConstants");
    if (!kPtr || !db.foundObject<volScalarField>("nuEKT"))
    {
        const Time& t = db.time();
        if (t.timeIndex() > t.startTimeIndex())
        {
            FatalErrorInFunction
                << "Patch " << p.name() << ": boundary condition "
                << patchType << " needs transportModel granularEKT (its"
                << " constants and the field nuEKT are missing)" << nl
                << exit(FatalError);
        }
        return false;
    }
    c1 = kPtr->get<scalar>("c1");
    c4 = kPtr->get<scalar>("c4");
    K = kPtr->get<scalar>("K");
    d = kPtr->get<scalar>("d");
    nuS = kPtr->get<scalar>("nu_s");
    return true;
}


// ************************************************************************* //
