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

#include "lowIBarkerGray.H"
#include "ektTheory.H"
#include "ektDictionaryIO.H"
#include "OStringStream.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{
    defineTypeNameAndDebug(lowIBarkerGray, 0);
}
}


const Foam::Enum<Foam::muILaws::lowIBarkerGray::lowIType>
Foam::muILaws::lowIBarkerGray::lowITypeNames
({
    { lowIType::none, "none" },
    { lowIType::BarkerGray, "BarkerGray" },
});


const Foam::scalar Foam::muILaws::lowIBarkerGray::defaultAlpha = 1.9;

const Foam::scalar Foam::muILaws::lowIBarkerGray::ISearchMin = 1e-12;

const Foam::label Foam::muILaws::lowIBarkerGray::nJoinSamples = 400;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    //- Bisection in ln I of the interval [lo, hi] with pred(lo) false and
    //- pred(hi) true, down to adjacent doubles: on return lo is the last
    //- point found where pred is false, hi the first where it is true
    template<class Pred>
    void bisectLnI(scalar& lo, scalar& hi, const Pred& pred)
    {
        for (label iter = 0; iter < 200; ++iter)
        {
            // The geometric mean, without overflow of lo*hi
            const scalar mid = std::sqrt(lo)*std::sqrt(hi);
            if (!(mid > lo && mid < hi))
            {
                break;
            }
            if (pred(mid))
            {
                hi = mid;
            }
            else
            {
                lo = mid;
            }
        }
    }

    //- Upper end of the searches: just below I_freeze, safely on the dense
    //- side of the slope jump there (within a few ulp of I_freeze the
    //- inverse solve may land on either side, where n = 0)
    scalar searchEnd(const scalar IFreeze)
    {
        return IFreeze*(1 - 1e-10);
    }

    //- n + 1 points uniform in ln I from a to b, the ends exact
    scalar gridPoint(const scalar a, const scalar b, const label k, const label n)
    {
        if (k == 0)
        {
            return a;
        }
        if (k == n)
        {
            return b;
        }
        const scalar la = std::log(a);
        return std::exp(la + (std::log(b) - la)*scalar(k)/scalar(n));
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::muILaws::lowIBarkerGray::checkBase(const dictionary& coeffs) const
{
    const muILaw& b = *base_;

    if (!(b.wellPosedSearchEnd() > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'lowIRegularisation' = BarkerGray is not legal with law "
            << b.lawName()
            << (b.hasRange() ? " (a user table, law user in the file)" : "")
            << ": the low-I branch of Barker & Gray (2017) is joined to a"
            << " curve whose well-posed window it can locate: the laws"
            << " EKTdirect, EKTtable, tableFile with an EKT table (law EKT in"
            << " the file) and JopForterrePouliquen.  Use lowIRegularisation"
            << " none (the default) with law " << b.lawName() << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::muILaws::lowIBarkerGray::baseC(const scalar I) const
{
    const scalar m = base_->mu(I);
    return criterion(m, slopeExponent(m, base_->dmudlnI(I)));
}


Foam::scalar Foam::muILaws::lowIBarkerGray::baseRatio(const scalar I) const
{
    const scalar m = base_->mu(I);
    const scalar d = base_->dmudlnI(I);
    return (d > 0) ? m*m*m/(2*d) : GREAT;
}


void Foam::muILaws::lowIBarkerGray::findNeutral()
{
    const scalar IUp = searchEnd(IFreeze_);
    const scalar IMin = ISearchMin;

    const label n =
        max
        (
            label(64),
            label(std::ceil(64*std::log10(IUp/IMin)))
        );

    if (!(baseC(IMin) > 0))
    {
        FatalErrorInFunction
            << "The law " << base_->lawName() << " is well posed at I = "
            << IMin << " (C = " << baseC(IMin) << " <= 0): no low-I"
            << " ill-posed band to regularise (internal error: the EKT curve"
            << " has C -> mu_s^2 > 0 as I -> 0)" << exit(FatalError);
    }

    // First sample with C <= 0: the neutral point is in the interval below
    label k = 1;
    while (k <= n && baseC(gridPoint(IMin, IUp, k, n)) > 0)
    {
        ++k;
    }
    if (k > n)
    {
        FatalErrorInFunction
            << "The law " << base_->lawName() << " is ill-posed (C > 0)"
            << " everywhere in [" << IMin << ", I_freeze = " << IFreeze_
            << "): no well-posed point to join the low-I branch to"
            << exit(FatalError);
    }
    // The well-posed end of the bracket
    {
        scalar lo = gridPoint(IMin, IUp, k - 1, n);
        scalar hi = gridPoint(IMin, IUp, k, n);
        bisectLnI(lo, hi, [this](const scalar I) { return baseC(I) <= 0; });
        INeutral_ = hi;
    }

    // The end of the well-posed range: the next sign change, else I_freeze
    IWellPosedEnd_ = IUp;
    for (label j = k + 1; j <= n; ++j)
    {
        if (baseC(gridPoint(IMin, IUp, j, n)) > 0)
        {
            // The well-posed end of the bracket again: its lower end
            scalar lo = max(INeutral_, gridPoint(IMin, IUp, j - 1, n));
            scalar hi = gridPoint(IMin, IUp, j, n);
            bisectLnI(lo, hi, [this](const scalar I) { return baseC(I) > 0; });
            IWellPosedEnd_ = lo;
            break;
        }
    }

    ratioNeutral_ = baseRatio(INeutral_);
    ratioEnd_ = baseRatio(IWellPosedEnd_);

    // The smallest legal alphaBG.  EKT laws: the value at I_freeze (as the
    // Python reference, docs/wellposedness.md).  A closed form that is
    // ill-posed again at high I (JopForterrePouliquen with mu_inf = 0, where
    // mu^2/(2 n) -> 2 at both ends of the window): the smallest sample
    ratioMin_ = ratioEnd_;
    if (!base_->theory())
    {
        ratioMin_ = min(ratioNeutral_, ratioEnd_);
        for (label j = 1; j < nJoinSamples; ++j)
        {
            ratioMin_ =
                min
                (
                    ratioMin_,
                    baseRatio
                    (
                        gridPoint(INeutral_, IWellPosedEnd_, j, nJoinSamples)
                    )
                );
        }
    }
}


Foam::scalar Foam::muILaws::lowIBarkerGray::joinForAlpha(const scalar a) const
{
    if (a >= ratioNeutral_)
    {
        return INeutral_;
    }

    const label n = nJoinSamples;
    const scalar lo = INeutral_;
    const scalar hi = IWellPosedEnd_;

    label k = 1;
    while (k < n && baseRatio(gridPoint(lo, hi, k, n)) > a)
    {
        ++k;
    }
    // (a >= ratioMin_, the smallest sample: a crossing exists up to k = n)
    scalar IBelow = gridPoint(lo, hi, k - 1, n);
    scalar IAbove = gridPoint(lo, hi, k, n);
    bisectLnI
    (
        IBelow,
        IAbove,
        [this, a](const scalar I) { return baseRatio(I) <= a; }
    );
    return IAbove;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::muILaws::lowIBarkerGray::lowIBarkerGray
(
    const dictionary& coeffs,
    autoPtr<muILaw>&& base
)
:
    muILaw(coeffs),
    base_(std::move(base)),
    IFreeze_(0),
    INeutral_(0),
    IWellPosedEnd_(0),
    ratioNeutral_(0),
    ratioEnd_(0),
    ratioMin_(0),
    IJoin_(0),
    muJoin_(0),
    nJoin_(0),
    CJoin_(0),
    alpha_(0),
    logA_(0),
    IBelowMuS_(0)
{
    checkBase(coeffs);

    // I_freeze of the wrapped law's theory, or a closed form's bound
    IFreeze_ = base_->wellPosedSearchEnd();

    findNeutral();

    const bool hasAlpha = ektIO::find(coeffs, "alphaBG");
    const bool hasJoin = ektIO::find(coeffs, "I_join");

    if (hasAlpha && hasJoin)
    {
        FatalIOErrorInFunction(coeffs)
            << "Entries 'alphaBG' and 'I_join' of lowIRegularisation"
            << " BarkerGray are exclusive: the C1 join fixes one from the"
            << " other (alpha = mu_j^2/(2 n_j) at I_join); give one of them,"
            << " or neither (alphaBG " << ektIO::num(defaultAlpha).c_str()
            << ")" << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }

    if (hasJoin)
    {
        const bool toFreeze = (IWellPosedEnd_ == searchEnd(IFreeze_));
        IJoin_ = ektIO::getScalar
        (
            coeffs,
            "I_join",
            dimless,
            toFreeze
          ? ektIO::range(INeutral_, true, IFreeze_, false)
          : ektIO::range(INeutral_, true, IWellPosedEnd_, true),
            "join of the Barker-Gray low-I branch [-], on the well-posed part"
            " of the EKT curve: from the neutral point I_N to I_freeze (or to"
            " the end of the law's well-posed range, e.g. a table's I_max)"
        );
    }
    else
    {
        OStringStream meaning;
        meaning
            << "constant of the Barker-Gray low-I branch"
            << " mu = (alphaBG/ln(A/I))^(1/2) [-]; the join is the smallest"
            << " I >= I_N = " << ektIO::num(INeutral_).c_str()
            << " where the EKT curve has mu^2/(2 n) = alphaBG; legal:"
            << " between its values at I_freeze and at I_N, default "
            << ektIO::num(defaultAlpha).c_str();
        const scalar a = ektIO::getScalarOrDefault
        (
            coeffs,
            "alphaBG",
            dimless,
            ektIO::range::closed(ratioMin_, ratioNeutral_),
            meaning.str(),
            defaultAlpha
        );
        if (!hasAlpha && !(a >= ratioMin_ && a <= ratioNeutral_))
        {
            ektIO::rangeError
            (
                coeffs,
                "alphaBG",
                a,
                ektIO::range::closed(ratioMin_, ratioNeutral_).str("alphaBG")
              + " (the default does not fit this material: give alphaBG"
                " or I_join)",
                meaning.str()
            );
        }
        IJoin_ = joinForAlpha(a);
    }

    // The join: value and slope of the wrapped law
    muJoin_ = base_->mu(IJoin_);
    nJoin_ = slopeExponent(muJoin_, base_->dmudlnI(IJoin_));
    CJoin_ = criterion(muJoin_, nJoin_);

    if (!(CJoin_ <= 0 && nJoin_ > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'I_join' = " << ektIO::num(IJoin_).c_str()
            << ": the EKT curve is ill-posed there (C = "
            << ektIO::num(CJoin_).c_str() << " > 0); legal: "
            << ektIO::num(INeutral_).c_str() << " <= I_join <= "
            << ektIO::num(IWellPosedEnd_).c_str() << nl
            << "    in dictionary " << coeffs.name() << nl
            << exit(FatalIOError);
    }

    alpha_ = muJoin_*muJoin_/(2*nJoin_);
    logA_ = std::log(IJoin_) + 1/(2*nJoin_);

    const scalar muS = base_->muStatic();
    IBelowMuS_ = std::exp(logA_ - alpha_/(muS*muS));
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::muILaw> Foam::muILaws::lowIBarkerGray::New
(
    const dictionary& coeffs,
    autoPtr<muILaw>&& base
)
{
    if (readType(coeffs) == lowIType::BarkerGray)
    {
        return autoPtr<muILaw>(new lowIBarkerGray(coeffs, std::move(base)));
    }
    return std::move(base);
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::muILaws::lowIBarkerGray::lowIType
Foam::muILaws::lowIBarkerGray::readType(const dictionary& coeffs)
{
    const lowIType deflt = lowIType::none;
    return ektIO::getEnum
    (
        coeffs,
        "lowIRegularisation",
        lowITypeNames,
        "the well-posed low-I treatment of the mu(I) curve",
        &deflt
    );
}


Foam::wordList Foam::muILaws::lowIBarkerGray::keywords(const lowIType t)
{
    if (t == lowIType::BarkerGray)
    {
        return wordList({"lowIRegularisation", "alphaBG", "I_join"});
    }
    return wordList({"lowIRegularisation"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::muILaws::lowIBarkerGray::evaluate
(
    const UList<scalar>& I,
    UList<scalar>& mu,
    UList<scalar>* alphaPtr,
    UList<scalar>* LPtr
) const
{
    base_->evaluate(I, mu, alphaPtr, LPtr);

    const scalar IJ = IJoin_;
    const scalar a = alpha_;
    const scalar lA = logA_;
    forAll(I, i)
    {
        const scalar Ii = I[i];
        if (Ii < IJ)
        {
            mu[i] = (Ii > 0) ? std::sqrt(a/(lA - std::log(Ii))) : 0;
        }
    }
}


void Foam::muILaws::lowIBarkerGray::writeInfo(Ostream& os) const
{
    base_->writeInfo(os);
    os  << "; lowIRegularisation BarkerGray: mu = (alpha/(ln A - ln I))^(1/2)"
        << " for I < I_join (ill-posed EKT band I < I_N " << INeutral_
        << "): I_join " << IJoin_ << ", alpha " << alpha_
        << ", ln A " << logA_ << ", mu_join " << muJoin_
        << ", n_join " << nJoin_ << ", C_join " << CJoin_
        << ", mu(0) = 0, mu < mu_s below I " << IBelowMuS_;
}


// ************************************************************************* //
