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

Class
    Foam::muILaws::lowIBarkerGray

Description
    A well-posed low-I branch for the EKT mu(I) curve: the form of Barker &
    Gray (2017) joined to the EKT curve with continuous value and slope (C1),
    as derived in docs/wellposedness.md.  A decorator: it wraps the law
    selected by \c law (EKTdirect, EKTtable, or tableFile with an EKT
    table), so every EKT law gets it through this one code path; the same
    code joins it to JopForterrePouliquen (the closed form of Barker & Gray
    2017 themselves, who join it C0 at I_N; here C1 at I_join, the window
    searched up to I = 1e3 instead of I_freeze).

    Well-posedness (Barker, Schaeffer, Bohorquez & Gray 2015): with
    \verbatim
        n = (d mu/d ln I)/mu,
        C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2,
    \endverbatim
    the incompressible mu(I) equations are linearly ill-posed where C > 0.
    The EKT curve has mu -> mu_s > 0 and n -> 0 as I -> 0, hence C -> mu_s^2
    > 0: it is ill-posed for I < I_N (the neutral point, C(I_N) = 0: about
    1e-3 for mu_p = 0 and 0.05 for mu_p = 0.5 at e_n = 0.7), and again for
    I > I_freeze (mu = mu_inf constant, n = 0), which this class does not
    change.

    The regularised curve:
    \verbatim
        mu(I)         = (alpha/(ln A - ln I))^(1/2)   0 < I < I_join
                      = 0                             I = 0
                      = mu_EKT(I)                     I >= I_join
        d mu/d ln I   = mu^3/(2 alpha)                on the branch
        alpha         = mu_j^2/(2 n_j),    ln A = ln I_join + 1/(2 n_j)
    \endverbatim
    with mu_j and n_j the values of the wrapped (EKT) law at I_join, so value
    and slope are continuous there.  On the branch n = mu^2/(2 alpha), and
    C <= max(1 - 2/alpha, C_EKT(I_join)/mu_j^2) mu^2 <= 0: well posed for
    every I < I_freeze (proof in docs/wellposedness.md).

    Default join: the smallest I >= I_N at which the EKT curve has
    mu^2/(2 n) = alphaBG = 1.9 (Barker & Gray's alpha), which keeps
    C/mu^2 <= 1 - 2/1.9 as I -> 0; it lies 2-4 % above I_N.

    Constants (I_N, I_join, alpha, ln A) are computed once, at read time,
    from the wrapped law's own mu and d mu/d ln I (so the join is C1 for
    the curve actually used, a table included): I_N by sampling C on 64
    points per decade from I = 1e-12 to I_freeze and bisecting the sign
    change in ln I to adjacent doubles (the well-posed end is kept); I_join
    by sampling mu^3/(2 d mu/d ln I) on 400 points in ln I over
    [I_N, I_freeze) and bisecting its first crossing of alphaBG.  Per cell
    the cost over the wrapped law is one comparison and, below I_join, a
    log and a square root.

    Unchanged: the volume fraction alpha(I), its slope and the correlation
    length L(I) are those of the wrapped law (only mu is regularised), and
    so are the table range and its out-of-range counts.

    Effect on the quasi-static behaviour: the yield ratio is lost,
    mu -> 0 as I -> 0 (only logarithmically; mu(0) = 0 exactly), and mu is
    below the EKT mu_s for I < A exp(-alpha/mu_s^2) (6.1e-4 for mu_p = 0,
    3.1e-2 for mu_p = 0.5 at e_n = 0.7; at I = 1e-6 mu = 0.1119 instead of
    0.1144, and 0.2878 instead of 0.3882).  A pile or a layer on a slope
    below atan(mu_s) creeps slowly instead of stopping, and arrest angles
    are lower than those of the theory.  This is the price of
    well-posedness: no curve with mu(0) > 0 is well posed as I -> 0.

    Viscosity at rest: mu(0) = 0 exactly (the law, ektEval, the muI
    field), but the branch reaches 0 only at ln I = -inf: at the smallest
    positive normal double, I = 2.2e-308, it is still
    (alpha/(ln A + 708.4))^(1/2), about 0.05.  A zero stress where the
    strain rate is exactly zero would give nu = 0 with the regularisations
    additive and Papanastasiou (simpleFoam from rest then stops on a
    singular momentum matrix), so granularRheology forms nu with
    max(mu, mu(2.2e-308)): only cells with I < 2.2e-308 are affected.  With
    cap and none such cells get nuMax (nuLimit), as without the branch.

Usage
    In granularMuICoeffs, with law EKTdirect, EKTtable, tableFile (EKT
    table) or JopForterrePouliquen:
    \verbatim
        lowIRegularisation  BarkerGray;   // none | BarkerGray (default none)
        alphaBG             1.9;          // optional: branch constant [-],
                                          // between the EKT values of
                                          // mu^2/(2 n) at I_freeze and at
                                          // I_N (< 2); default 1.9
        // or  I_join       0.06;         // optional: join [-], in
                                          // [I_N, I_freeze); not with alphaBG
    \endverbatim
    Any other law with lowIRegularisation BarkerGray is a FatalIOError;
    alphaBG and I_join are unknown keywords with lowIRegularisation none.
    The constants are printed at start-up and by ektEval (-wellposedness
    prints them to 17 digits).

    References:
    \verbatim
        Barker, T., Schaeffer, D. G., Bohorquez, P., & Gray, J. M. N. T.
            (2015).  Well-posed and ill-posed behaviour of the mu(I)-
            rheology for granular flow.  J. Fluid Mech. 779, 794-818.
            doi:10.1017/jfm.2015.412
        Barker, T., & Gray, J. M. N. T. (2017).  Partial regularisation of
            the incompressible mu(I)-rheology for granular flow.
            J. Fluid Mech. 828, 5-32.  doi:10.1017/jfm.2017.428
    \endverbatim

SourceFiles
    lowIBarkerGray.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_lowIBarkerGray_H
#define muILaws_lowIBarkerGray_H

#include "muILaw.H"
#include "Enum.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                       Class lowIBarkerGray Declaration
\*---------------------------------------------------------------------------*/

class lowIBarkerGray
:
    public muILaw
{
public:

    //- The low-I treatments (keyword lowIRegularisation)
    enum class lowIType
    {
        none,
        BarkerGray
    };

    //- Their names: none BarkerGray
    static const Enum<lowIType> lowITypeNames;

    //- Barker & Gray (2017)'s alpha, the default of alphaBG
    static const scalar defaultAlpha;

    //- Lower end of the search for the neutral point
    static const scalar ISearchMin;

    //- Samples in ln I of mu^2/(2 n) on [I_N, end of the window]
    static const label nJoinSamples;


private:

    // Private data

        //- The wrapped (EKT) law
        autoPtr<muILaw> base_;

        //- I_freeze = I(nu = 0.49) of the wrapped law's theory, or the
        //- closed form's search end (wellPosedSearchEnd)
        scalar IFreeze_;

        //- Neutral point I_N: C > 0 below, C <= 0 at I_N
        scalar INeutral_;

        //- Upper end of the well-posed range above I_N (below I_freeze)
        scalar IWellPosedEnd_;

        //- mu^2/(2 n) of the wrapped law at I_N and at IWellPosedEnd_
        scalar ratioNeutral_;
        scalar ratioEnd_;

        //- The smallest mu^2/(2 n) on the window (the smallest alphaBG)
        scalar ratioMin_;

        //- The join
        scalar IJoin_;

        //- mu, n and C of the wrapped law at the join
        scalar muJoin_;
        scalar nJoin_;
        scalar CJoin_;

        //- Branch constants: alpha and ln A
        scalar alpha_;
        scalar logA_;

        //- Below it the regularised mu is below the wrapped law's mu(0)
        scalar IBelowMuS_;


    // Private Member Functions

        //- FatalIOError unless the wrapped law has a search end (an EKT
        //- law or JopForterrePouliquen)
        void checkBase(const dictionary& coeffs) const;

        //- C of the wrapped law at I
        scalar baseC(const scalar I) const;

        //- mu^2/(2 n) = mu^3/(2 d mu/d ln I) of the wrapped law at I
        scalar baseRatio(const scalar I) const;

        //- Find I_N and the upper end of the well-posed range
        void findNeutral();

        //- The first I >= I_N where baseRatio(I) = a
        scalar joinForAlpha(const scalar a) const;


public:

    //- Runtime type information
    TypeName("lowIBarkerGray");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary, wrapping base
        lowIBarkerGray(const dictionary& coeffs, autoPtr<muILaw>&& base);


    // Selectors

        //- The law to use: base itself for lowIRegularisation none (or
        //- absent), base wrapped for BarkerGray
        static autoPtr<muILaw> New
        (
            const dictionary& coeffs,
            autoPtr<muILaw>&& base
        );


    // Static Member Functions

        //- Read the keyword lowIRegularisation (default none)
        static lowIType readType(const dictionary& coeffs);

        //- The keywords the type t reads (including lowIRegularisation)
        static wordList keywords(const lowIType t);

        //- The criterion of Barker et al. (2015):
        //- C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2, ill-posed where C > 0;
        //- held at 1e300 (ill-posed) where |mu| >= 1e150 (a mu growing
        //- without bound, JopForterrePouliquen with mu_inf at huge I) and
        //- mu^2 would overflow, so that C is finite for every finite mu
        static scalar criterion(const scalar mu, const scalar n)
        {
            return
                (std::abs(mu) < 1e150)
              ? 4*n*n - 4*n + mu*mu*(1 - 0.5*n)*(1 - 0.5*n)
              : 1e300;
        }

        //- n = (d mu/d ln I)/mu (0 where mu = 0)
        static scalar slopeExponent(const scalar mu, const scalar dmudlnI)
        {
            return (mu > 0) ? dmudlnI/mu : 0;
        }


    //- Destructor
    virtual ~lowIBarkerGray() = default;


    // Member Functions

        // Access

            //- The wrapped, unregularised law
            const muILaw& base() const
            {
                return *base_;
            }

            scalar I_freeze() const { return IFreeze_; }
            scalar I_neutral() const { return INeutral_; }
            scalar I_join() const { return IJoin_; }
            scalar alphaBG() const { return alpha_; }
            scalar logA() const { return logA_; }
            scalar muJoin() const { return muJoin_; }
            scalar nJoin() const { return nJoin_; }
            scalar CJoin() const { return CJoin_; }
            scalar I_belowMuS() const { return IBelowMuS_; }

            //- Legal range of alphaBG: [alphaMin, alphaMax]
            scalar alphaMin() const { return ratioMin_; }
            scalar alphaMax() const { return ratioNeutral_; }


        // The law

            virtual const word& lawName() const
            {
                return base_->lawName();
            }

            virtual bool hasAlpha() const
            {
                return base_->hasAlpha();
            }

            virtual bool hasCorrelationLength() const
            {
                return base_->hasCorrelationLength();
            }

            //- The wrapped law's theory
            virtual const ektTheory* theory() const
            {
                return base_->theory();
            }

            //- mu(0) = 0 on the branch
            virtual scalar muStatic() const
            {
                return 0;
            }

            //- The branch below I_join (0 at I = 0), the wrapped law above
            virtual scalar mu(const scalar I) const
            {
                if (I < IJoin_)
                {
                    return (I > 0) ? std::sqrt(alpha_/(logA_ - std::log(I))) : 0;
                }
                return base_->mu(I);
            }

            virtual scalar alpha(const scalar I) const
            {
                return base_->alpha(I);
            }

            virtual scalar correlationLength(const scalar I) const
            {
                return base_->correlationLength(I);
            }

            //- mu^3/(2 alpha) on the branch, the wrapped law's above
            virtual scalar dmudlnI(const scalar I) const
            {
                if (I < IJoin_)
                {
                    const scalar m = mu(I);
                    return m*m*m/(2*alpha_);
                }
                return base_->dmudlnI(I);
            }

            virtual scalar dalphadlnI(const scalar I) const
            {
                return base_->dalphadlnI(I);
            }

            //- The wrapped law's evaluate, then mu replaced below I_join
            virtual void evaluate
            (
                const UList<scalar>& I,
                UList<scalar>& mu,
                UList<scalar>* alphaPtr = nullptr,
                UList<scalar>* LPtr = nullptr
            ) const;

            virtual void countOutOfRange
            (
                const UList<scalar>& I,
                label& nBelow,
                label& nAbove
            ) const
            {
                base_->countOutOfRange(I, nBelow, nAbove);
            }

            virtual bool hasRange() const
            {
                return base_->hasRange();
            }


        // Output

            //- The wrapped law's description, then the branch constants
            virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace muILaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
