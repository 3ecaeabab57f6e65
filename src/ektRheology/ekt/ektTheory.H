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
    Foam::ektTheory

Description
    The seed theory of ektFoam: simple shear of identical frictional spheres
    in extended kinetic theory, Berzi & Vescovi (2015), Table I and
    Eqs. (6)-(10), in the dense limit.  It maps the volume fraction nu to the
    inertial number I, the stress ratio mu = s/p and the correlation length
    L, and inverts that mapping: I -> (mu, alpha = nu, L).

    Material constants (computed once, at construction):
    \verbatim
        nu_s = 0.58 + (0.636 - 0.58) exp(-4.5 mu_p)      shear rigidity
        e    = e_n - 1.5 mu_p exp(-3 mu_p)              effective restitution
        J    = (1 + e_n)/2
             + (pi/4)(3 e_n - 1)(1 + e_n)^2/[24 - (1 - e_n)(11 - e_n)]
        R    = f3/f2 = 15 (1 - e^2)/(2 J)
        A    = 4 J/(5 sqrt(pi) (1 + e_n))
        a    = 26 (1 - e)/15,   nu_rcp = 0.64
    \endverbatim

    Table I with G = nu g0:
    \verbatim
        f1 = 2 (1 + e_n) nu G
        g0 = f (2 - nu)/(2 (1 - nu)^3) + (1 - f) 2/(nu_s - nu)
        f  = 1 (nu < 0.4),  (nu_s - nu)(nu + nu_s - 0.8)/(nu_s - 0.4)^2 else
        L* = R^(-1/2) B^(3/2),
        B  = 1 + a (nu - 0.49)/(nu_rcp - nu) for nu > 0.49, B = 1 else
    \endverbatim
    (B is the bracket of L* and a its coefficient, named as in
    docs/theory.md and in Python's ektfoam EKT model)

    Simple shear (Eqs. 6-9) then reduces to
    \verbatim
        mu = A (R/B)^(1/2)                 (Eq. 7; mu_inf = A R^(1/2), nu <= 0.49)
        L  = R^(1/3) L*^(2/3) = B          (Eq. 8; L = 1 for nu <= 0.49)
        I  = (R/(B f1))^(1/2)              (Eq. 9)
    \endverbatim

    Numerics (docs/theory.md): every function takes the gap x = nu_s - nu,
    never nu itself, because x ~ c I^2 reaches the double-precision spacing
    of nu near I ~ 1e-8.  With t = ln x, ln I(t) is written without forming
    1/x (x g0 is finite as x -> 0), so the whole range 0 < I < inf is
    covered; I = 0 gives exactly (nu_s, mu_s).  The inverse mapping solves
    ln I(t) = ln I_target with a bracketed, safeguarded Newton iteration
    (bisection fallback, at most maxIter_ steps) on t = ln x for
    nu >= 0.4 and on u = ln nu for nu < 0.4 (I > I_40), from the asymptote
    x = c I^2 (respectively the ideal-gas guess nu = (R/(2(1+e_n)))^(1/2)/I);
    it converges to a relative 1e-15 in x (respectively nu).  The exact
    derivatives d mu/d ln I and d alpha/d ln I come from the chain rule in
    closed form.

    Beyond I_40 = I(nu = 0.4) the dense-limit formulas (f = 1,
    Carnahan-Starling g0) are continued as they stand: mu = mu_inf and
    nu ~ 1/I (extrapolation; kinetic and streaming stresses are neglected).

    References:
    \verbatim
        Berzi, D., & Vescovi, D. (2015).
        Different singularities in the functions of extended kinetic theory
        at the origin of the yield stress in granular flows.
        Physics of Fluids, 27, 013302.  doi:10.1063/1.4905461
    \endverbatim

SourceFiles
    ektTheory.C

\*---------------------------------------------------------------------------*/

#ifndef ektTheory_H
#define ektTheory_H

#include "scalar.H"
#include "label.H"
#include "string.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class ektTheory Declaration
\*---------------------------------------------------------------------------*/

class ektTheory
{
public:

    //- Coarse initial guess of the inverse mapping: the unknown (t = ln x
    //- or u = ln nu) at nodes uniform in ln I, cubic Hermite with the exact
    //- slopes; filled at construction by the solver itself
    struct guessTable
    {
        scalar s0;
        scalar h;
        label n;
        scalar y[33];
        scalar dy[33];

        //- Hermite value at s (clamped to the table)
        inline scalar operator()(const scalar s) const;
    };

    //- The state of simple shear at one inertial number
    struct state
    {
        //- Inertial number
        scalar I;
        //- Gap nu_s - nu
        scalar x;
        //- Volume fraction nu
        scalar alpha;
        //- Stress ratio s/p
        scalar mu;
        //- Correlation length / d
        scalar L;
        //- d mu / d ln I
        scalar dmudlnI;
        //- d alpha / d ln I
        scalar dalphadlnI;
        //- Newton iterations used
        label nIter;
    };


    // Static data: the fixed volume fractions of the theory

        //- Random close packing, singularity of L*
        static const scalar nuRcp;

        //- Freezing point (L = 1 below)
        static const scalar nuFreeze;

        //- Start of the dense limit (f = 1 below)
        static const scalar nuDense;

        //- Maximum number of Newton steps of the inverse mapping
        static const label maxIter_;


private:

    // Private data

        //- Normal restitution
        scalar en_;

        //- Interparticle friction
        scalar mup_;

        //- Shear rigidity
        scalar nuS_;

        //- Effective restitution
        scalar e_;

        //- J of Table I
        scalar J_;

        //- R = f3/f2 = 15 (1 - e^2)/(2 J)
        scalar R_;

        //- ln R
        scalar lnR_;

        //- A = 4 J/(5 sqrt(pi)(1 + e_n)), mu = A (R/B)^(1/2)
        scalar A_;

        //- a = 26 (1 - e)/15
        scalar a_;

        //- C1 = 2 (1 + e_n), f1 = C1 nu^2 g0
        scalar C1_;

        //- D = (nu_s - 0.4)^2
        scalar D_;

        //- Gap at the freezing point, nu_s - 0.49
        scalar x49_;

        //- Gap at the start of the dense limit, nu_s - 0.4
        scalar x40_;

        //- nu_rcp - nu_s
        scalar dRcp_;

        //- Quasi-static stress ratio mu(nu_s)
        scalar muS_;

        //- Stress ratio for nu <= 0.49
        scalar muInf_;

        //- ln I at nu = 0.49 and nu = 0.4
        scalar lnI49_;
        scalar lnI40_;

        //- ln c of the asymptote x = c I^2
        scalar lnCAsym_;

        //- Initial guesses: dense below I_freeze (from ln I = lnIGuess0_),
        //- dense above, dilute up to 1e3 I_dense
        scalar lnIGuess0_;
        guessTable guessDenseLow_;
        guessTable guessDenseHigh_;
        guessTable guessDilute_;
        bool useGuess_;


    // Private Member Functions

        //- Fill a guess table on [s0, s1] with the solver (dense or dilute)
        void fillGuess(guessTable& g, scalar s0, scalar s1, bool dense);

        //- B and x dB/dnu at gap x; at x = x49 exactly the derivative is
        //- the one-sided limit from nu > 0.49 if denseSide, else 0
        inline void B
        (
            const scalar x,
            scalar& B,
            scalar& xdB,
            const bool denseSide = false
        ) const;

        //- Dense branch (nu >= 0.4): ln I and d ln I/d t at t = ln x
        void lnIDense
        (
            const scalar t,
            scalar& lnI,
            scalar& dlnIdt,
            const bool denseSide = false
        ) const
        {
            lnIDense(std::exp(t), t, lnI, dlnIdt, denseSide);
        }

        //- As above with the gap x = exp(t) given (exact at the breaks)
        void lnIDense
        (
            const scalar x,
            const scalar t,
            scalar& lnI,
            scalar& dlnIdt,
            const bool denseSide
        ) const;

        //- Dilute branch (nu < 0.4): ln I and d ln I/d u at u = ln nu
        void lnIDilute(const scalar u, scalar& lnI, scalar& dlnIdu) const;

        //- Solve ln I(t) = lnIt for t = ln x (dense branch, nu >= 0.4)
        scalar solveDense(const scalar lnIt, label& nIter) const;

        //- Solve ln I(u) = lnIt for u = ln nu (dilute branch, nu < 0.4)
        scalar solveDilute(const scalar lnIt, label& nIter) const;


public:

    // Constructors

        //- Construct from the normal restitution and the interparticle
        //- friction; FatalError on a parameter set the theory rejects
        ektTheory(const scalar e_n, const scalar mu_p);


    // Static Member Functions

        //- Shear rigidity nu_s(mu_p)
        static scalar shearRigidity(const scalar mu_p);

        //- Effective restitution e(e_n, mu_p)
        static scalar effectiveRestitution(const scalar e_n, const scalar mu_p);

        //- Empty if (e_n, mu_p) is legal, else the reason
        static string checkParameters(const scalar e_n, const scalar mu_p);


    // Member Functions

        // Constants

            scalar e_n() const { return en_; }
            scalar mu_p() const { return mup_; }
            scalar nu_s() const { return nuS_; }
            scalar e() const { return e_; }
            scalar J() const { return J_; }
            scalar R() const { return R_; }

            //- Quasi-static (yield) stress ratio mu(I = 0)
            scalar mu_s() const { return muS_; }

            //- Stress ratio for I >= I_freeze (nu <= 0.49)
            scalar mu_inf() const { return muInf_; }

            //- I(nu = 0.49)
            scalar I_freeze() const;

            //- I(nu = 0.4)
            scalar I_dense() const;


        // Forward mapping, of the volume fraction 0 < nu <= nu_s

            //- Radial distribution function at contact g0
            scalar g0(const scalar nu) const;

            //- Inertial number I(nu) (Eq. 9); 0 at nu = nu_s
            scalar inertialNumber(const scalar nu) const;

            //- Stress ratio mu(nu) (Eq. 7)
            scalar stressRatio(const scalar nu) const;

            //- Correlation length L(nu)/d (Eq. 8), 1 for nu <= 0.49
            scalar correlationLength(const scalar nu) const;

            //- The full state at volume fraction 0 < nu <= nu_s, without a
            //- solve.  At nu = 0.49, where d mu/d ln I and d alpha/d ln I
            //- jump, denseSide selects the one-sided limit from nu > 0.49
            //- (I < I_freeze) or, if false, from nu < 0.49
            state stateAt(const scalar nu, const bool denseSide) const;


        // Inverse mapping, of the inertial number I >= 0

            //- The full state at I
            state evaluate(const scalar I) const;

            //- Gap x = nu_s - nu at I (the unknown of the solve)
            scalar gap(const scalar I, label& nIter) const;

            //- Stress ratio mu(I)
            scalar mu(const scalar I) const;

            //- Volume fraction nu(I)
            scalar alpha(const scalar I) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
