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

#include "EKTdirect.H"
#include "ektDictionaryIO.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{
    defineTypeNameAndDebug(EKTdirect, 0);
    addToRunTimeSelectionTable(muILaw, EKTdirect, dictionary);
    addMuILawKeywords(EKTdirect, {"e_n", "mu_p"});
}
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::ektTheory Foam::muILaws::EKTdirect::readTheory(const dictionary& coeffs)
{
    const scalar e_n = ektIO::getScalar
    (
        coeffs,
        "e_n",
        dimless,
        ektIO::range::leftOpen(0, 1),
        "normal restitution [-]"
    );
    const scalar mu_p = ektIO::getScalar
    (
        coeffs,
        "mu_p",
        dimless,
        ektIO::range::ge(0),
        "interparticle friction [-]"
    );

    // The relation between them: the theory's own check, as an IO error
    const string why(ektTheory::checkParameters(e_n, mu_p));
    if (!why.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "Entries 'e_n' = " << ektIO::num(e_n).c_str()
            << " and 'mu_p' = " << ektIO::num(mu_p).c_str() << ": "
            << why.c_str() << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }

    return ektTheory(e_n, mu_p);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muILaws::EKTdirect::EKTdirect(const dictionary& coeffs)
:
    muILaw(coeffs),
    theory_(readTheory(coeffs))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muILaws::EKTdirect::evaluate
(
    const UList<scalar>& I,
    UList<scalar>& mu,
    UList<scalar>* alphaPtr,
    UList<scalar>* LPtr
) const
{
    if (!alphaPtr && !LPtr)
    {
        forAll(I, i)
        {
            mu[i] = theory_.evaluate(I[i]).mu;
        }
        return;
    }

    forAll(I, i)
    {
        const ektTheory::state s(theory_.evaluate(I[i]));
        mu[i] = s.mu;
        if (alphaPtr)
        {
            (*alphaPtr)[i] = s.alpha;
        }
        if (LPtr)
        {
            (*LPtr)[i] = s.L;
        }
    }
}


void Foam::muILaws::EKTdirect::writeInfo(Ostream& os) const
{
    const ektTheory& th = theory_;
    os  << typeName << ": e_n " << th.e_n() << ", mu_p " << th.mu_p()
        << " (e " << th.e() << ", nu_s " << th.nu_s()
        << ", mu_s " << th.mu_s() << ", mu_inf " << th.mu_inf()
        << ", I_freeze " << th.I_freeze() << ", I_dense " << th.I_dense()
        << ")";
}


// ************************************************************************* //
