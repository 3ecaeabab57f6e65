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

#include "ektTheory.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"
#include "error.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::ektTheory::nuRcp = 0.64;
const Foam::scalar Foam::ektTheory::nuFreeze = 0.49;
const Foam::scalar Foam::ektTheory::nuDense = 0.4;
const Foam::label Foam::ektTheory::maxIter_ = 60;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    //- Carnahan-Starling part of g0: (2 - nu)/(2 (1 - nu)^3)
    inline double csP(const double nu)
    {
        const double omn = 1.0 - nu;
        return (2.0 - nu)/(2.0*omn*omn*omn);
    }

    //- Its derivative d/dnu: (5 - 2 nu)/(2 (1 - nu)^4)
    inline double csdP(const double nu)
    {
        const double omn = 1.0 - nu;
        const double omn2 = omn*omn;
        return (5.0 - 2.0*nu)/(2.0*omn2*omn2);
    }

    const double eps = std::numeric_limits<double>::epsilon();
}


// * * * * * * * * * * * * * * * guessTable  * * * * * * * * * * * * * * * //

inline Foam::scalar Foam::ektTheory::guessTable::operator()
(
    const scalar s
) const
{
    const scalar r = (s - s0)/h;
    label i = static_cast<label>(std::floor(r));
    i = (i < 0) ? 0 : (i > n - 1 ? n - 1 : i);
    scalar t = r - i;
    t = (t < 0) ? 0 : (t > 1 ? 1 : t);
    const scalar omt = 1 - t;
    return
        (1 + 2*t)*omt*omt*y[i] + t*t*(3 - 2*t)*y[i + 1]
      + h*(t*omt*omt*dy[i] + t*t*(t - 1)*dy[i + 1]);
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::ektTheory::shearRigidity(const scalar mu_p)
{
    return 0.58 + (0.636 - 0.58)*std::exp(-4.5*mu_p);
}


Foam::scalar Foam::ektTheory::effectiveRestitution
(
    const scalar e_n,
    const scalar mu_p
)
{
    return e_n - 1.5*mu_p*std::exp(-3.0*mu_p);
}


Foam::string Foam::ektTheory::checkParameters
(
    const scalar e_n,
    const scalar mu_p
)
{
    OStringStream os;

    if (!(e_n > 0 && e_n <= 1))
    {
        os  << "normal restitution e_n = " << e_n
            << " is out of range: legal e_n in (0, 1]";
    }
    else if (!(mu_p >= 0 && std::isfinite(mu_p)))
    {
        os  << "interparticle friction mu_p = " << mu_p
            << " is out of range: legal mu_p >= 0 (finite)";
    }
    else
    {
        const scalar e = effectiveRestitution(e_n, mu_p);
        if (!(e > 0 && e < 1))
        {
            os  << "effective restitution e = e_n - 1.5 mu_p exp(-3 mu_p) = "
                << e << " (e_n = " << e_n << ", mu_p = " << mu_p
                << ") is out of range: the theory needs 0 < e < 1"
                << " (e = 1, i.e. e_n = 1 with mu_p = 0, has no dissipation"
                << " and no steady shear; e <= 0 happens for"
                << " e_n <= 0.184 near mu_p = 1/3)";
        }
    }

    return os.str();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::ektTheory::B
(
    const scalar x,
    scalar& B,
    scalar& xdB,
    const bool denseSide
) const
{
    if (x < x49_ || (denseSide && x == x49_))
    {
        // nu > 0.49: B = 1 + a (nu - 0.49)/(nu_rcp - nu)
        const scalar den = dRcp_ + x;
        B = 1.0 + a_*(x49_ - x)/den;
        xdB = x*a_*(nuRcp - nuFreeze)/(den*den);
    }
    else
    {
        B = 1.0;
        xdB = 0.0;
    }
}


void Foam::ektTheory::lnIDense
(
    const scalar x,
    const scalar t,
    scalar& lnI,
    scalar& dlnIdt,
    const bool denseSide
) const
{
    const scalar nu = nuS_ - x;
    const scalar a = x40_ - x;                  // nu - 0.4 >= 0

    const scalar P = csP(nu);
    const scalar dP = csdP(nu);
    const scalar f = x*(x40_ + a)/D_;           // blending f
    const scalar df = -2.0*a/D_;                // df/dnu

    // x g0 and x^2 dg0/dnu, finite as x -> 0
    const scalar xg0 = x*f*P + 2.0*a*a/D_;
    const scalar x2dg0 = x*x*(df*P + f*dP) + 2.0*(2.0*a*x + a*a)/D_;

    scalar Bx, xdB;
    B(x, Bx, xdB, denseSide);

    lnI = 0.5*(lnR_ - std::log(Bx) - std::log(C1_*nu*nu*xg0) + t);
    dlnIdt = 0.5*(xdB/Bx + 2.0*x/nu + x2dg0/xg0);
}


void Foam::ektTheory::lnIDilute
(
    const scalar u,
    scalar& lnI,
    scalar& dlnIdu
) const
{
    // In logs: nu^2 underflows to 0 for I above ~1e154 (log(0) then traps);
    // exp(u) itself may underflow to 0, where P = 1 (the ideal gas)
    const scalar nu = std::exp(u);
    const scalar P = csP(nu);

    lnI = 0.5*(lnR_ - std::log(C1_) - 2.0*u - std::log(P));
    dlnIdu = -(1.0 + 0.5*nu*csdP(nu)/P);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ektTheory::ektTheory(const scalar e_n, const scalar mu_p)
:
    en_(e_n),
    mup_(mu_p)
{
    const string why(checkParameters(e_n, mu_p));
    if (!why.empty())
    {
        FatalErrorInFunction
            << "Extended kinetic theory rejects the parameters: " << why
            << exit(FatalError);
    }

    const scalar pi = constant::mathematical::pi;

    nuS_ = shearRigidity(mup_);
    e_ = effectiveRestitution(en_, mup_);
    J_ =
        0.5*(1.0 + en_)
      + 0.25*pi*(3.0*en_ - 1.0)*(1.0 + en_)*(1.0 + en_)
       /(24.0 - (1.0 - en_)*(11.0 - en_));
    R_ = 15.0*(1.0 - e_*e_)/(2.0*J_);
    lnR_ = std::log(R_);
    A_ = 4.0*J_/(5.0*std::sqrt(pi)*(1.0 + en_));
    a_ = 26.0*(1.0 - e_)/15.0;
    C1_ = 2.0*(1.0 + en_);
    x40_ = nuS_ - nuDense;
    D_ = x40_*x40_;
    x49_ = nuS_ - nuFreeze;
    dRcp_ = nuRcp - nuS_;

    scalar B0, xdB0;
    B(0.0, B0, xdB0);
    muS_ = A_*std::sqrt(R_/B0);
    muInf_ = A_*std::sqrt(R_);

    scalar dummy;
    lnIDense(std::log(x49_), lnI49_, dummy);
    lnIDense(std::log(x40_), lnI40_, dummy);

    // x -> 0: x g0 -> 2, ln I -> (ln R - ln B0 - ln(2 C1 nu_s^2) + t)/2
    lnCAsym_ = -lnR_ + std::log(B0) + std::log(2.0*C1_*nuS_*nuS_);

    // Initial guesses of the inverse mapping (the solver without them
    // fills them)
    useGuess_ = false;
    lnIGuess0_ = std::log(1e-5);
    fillGuess(guessDenseLow_, lnIGuess0_, lnI49_, true);
    fillGuess(guessDenseHigh_, lnI49_, lnI40_, true);
    fillGuess(guessDilute_, lnI40_, lnI40_ + std::log(1e3), false);
    useGuess_ = true;

    // The theory's I(nu) must decrease monotonically on (0.4, nu_s):
    // check the slope on a grid (it is positive for all legal sets seen,
    // but a parameter set violating it is rejected, not silently used)
    for (label k = 0; k <= 200; ++k)
    {
        const scalar x = x40_*std::pow(1e-12, scalar(k)/200.0);
        scalar lnI, dlnIdt;
        lnIDense(std::log(x), lnI, dlnIdt);
        if (!(dlnIdt > 0) || !std::isfinite(lnI))
        {
            FatalErrorInFunction
                << "Extended kinetic theory with e_n = " << en_
                << ", mu_p = " << mup_ << " gives a non-monotone I(nu) at"
                << " nu = " << nuS_ - x << ": the inverse mapping I -> nu"
                << " is not unique; parameter set rejected"
                << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ektTheory::I_freeze() const
{
    return std::exp(lnI49_);
}


Foam::scalar Foam::ektTheory::I_dense() const
{
    return std::exp(lnI40_);
}


Foam::scalar Foam::ektTheory::g0(const scalar nu) const
{
    if (nu < nuDense)
    {
        return csP(nu);
    }
    const scalar x = nuS_ - nu;
    const scalar a = x40_ - x;
    const scalar f = x*(x40_ + a)/D_;
    return f*csP(nu) + 2.0*a*a/(D_*x);
}


Foam::scalar Foam::ektTheory::inertialNumber(const scalar nu) const
{
    if (nu >= nuS_)
    {
        return 0;
    }
    scalar lnI, d;
    if (nu >= nuDense)
    {
        lnIDense(std::log(nuS_ - nu), lnI, d);
    }
    else
    {
        lnIDilute(std::log(nu), lnI, d);
    }
    return std::exp(lnI);
}


Foam::scalar Foam::ektTheory::stressRatio(const scalar nu) const
{
    scalar Bx, xdB;
    B(nuS_ - nu, Bx, xdB);
    return A_*std::sqrt(R_/Bx);
}


Foam::scalar Foam::ektTheory::correlationLength(const scalar nu) const
{
    scalar Bx, xdB;
    B(nuS_ - nu, Bx, xdB);
    return Bx;
}


void Foam::ektTheory::fillGuess
(
    guessTable& g,
    const scalar s0,
    const scalar s1,
    const bool dense
)
{
    g.n = 32;
    g.s0 = s0;
    g.h = (s1 - s0)/g.n;
    for (label j = 0; j <= g.n; ++j)
    {
        // Nodes at the table ends nudged inside, so that the slope is the
        // one of the segment's side of a kink
        const scalar s =
            s0 + g.h*((j == 0) ? 1e-9 : (j == g.n) ? g.n - 1e-9 : j);
        label nIter;
        scalar lnI, dlnI;
        if (dense)
        {
            g.y[j] = solveDense(s, nIter);
            lnIDense(g.y[j], lnI, dlnI);
        }
        else
        {
            g.y[j] = solveDilute(s, nIter);
            lnIDilute(g.y[j], lnI, dlnI);
        }
        g.dy[j] = 1/dlnI;
    }
}


Foam::scalar Foam::ektTheory::solveDense
(
    const scalar lnIt,
    label& nIter
) const
{
    // t = ln x in (-inf, ln x40], ln I increasing in t
    const scalar Ftol = 8*eps*(1 + std::abs(lnIt));
    const scalar noBound = -std::numeric_limits<double>::max();

    scalar thi = std::log(x40_);
    scalar tlo = noBound;
    scalar t = std::min(2*lnIt + lnCAsym_, thi);
    if (useGuess_ && lnIt > lnIGuess0_)
    {
        t = std::min
        (
            (lnIt < lnI49_) ? guessDenseLow_(lnIt) : guessDenseHigh_(lnIt),
            thi
        );
    }

    for (nIter = 1; nIter <= maxIter_; ++nIter)
    {
        scalar F, dF;
        lnIDense(t, F, dF);
        F -= lnIt;

        if (std::abs(F) <= Ftol)
        {
            break;
        }
        if (F > 0)
        {
            thi = t;
        }
        else
        {
            tlo = t;
        }

        scalar tn = t - F/dF;
        if (!(tn > tlo && tn < thi))
        {
            // Newton left the bracket: bisect or, with no lower bound yet,
            // step down by more than the asymptotic slope 1/2 suggests
            tn = (tlo > noBound) ? 0.5*(tlo + thi) : t - 4*std::abs(F) - 1;
        }

        const scalar dt = tn - t;
        t = tn;
        if (std::abs(dt) <= 1e-14*(1 + std::abs(t)))
        {
            break;
        }
    }

    return t;
}


Foam::scalar Foam::ektTheory::solveDilute
(
    const scalar lnIt,
    label& nIter
) const
{
    // u = ln nu, ln I decreasing in u.  Bracket: F(ln nu_hi) <= 0 with the
    // ideal-gas nu_hi (g0 >= 1), F(ln nu_lo) >= 0 since g0 <= g0(0.4)
    const scalar Ftol = 8*eps*(1 + std::abs(lnIt));

    scalar uhi = std::min(std::log(nuDense), 0.5*std::log(R_/C1_) - lnIt);
    scalar ulo = std::log(nuDense) + lnI40_ - lnIt;
    scalar u = uhi;
    if (useGuess_ && lnIt < guessDilute_.s0 + guessDilute_.n*guessDilute_.h)
    {
        const scalar ug = guessDilute_(lnIt);
        if (ug > ulo && ug < uhi)
        {
            u = ug;
        }
    }

    for (nIter = 1; nIter <= maxIter_; ++nIter)
    {
        scalar F, dF;
        lnIDilute(u, F, dF);
        F -= lnIt;

        if (std::abs(F) <= Ftol)
        {
            break;
        }
        if (F > 0)
        {
            ulo = u;
        }
        else
        {
            uhi = u;
        }

        scalar un = u - F/dF;
        if (!(un > ulo && un < uhi))
        {
            un = 0.5*(ulo + uhi);
        }

        const scalar du = un - u;
        u = un;
        if (std::abs(du) <= 1e-14*(1 + std::abs(u)))
        {
            break;
        }
    }

    return u;
}


Foam::ektTheory::state Foam::ektTheory::stateAt
(
    const scalar nu,
    const bool denseSide
) const
{
    state s;
    s.nIter = 0;

    if (nu >= nuS_)
    {
        return evaluate(0);
    }

    if (nu >= nuDense)
    {
        // Gap from the constants where nu is one of them (exact x49, x40)
        const scalar x =
            (nu == nuFreeze) ? x49_ : (nu == nuDense) ? x40_ : nuS_ - nu;
        const scalar t = std::log(x);

        scalar lnI, dlnIdt, Bx, xdB;
        lnIDense(x, t, lnI, dlnIdt, denseSide);
        B(x, Bx, xdB, denseSide);

        s.I = std::exp(lnI);
        s.x = x;
        s.alpha = nu;
        s.mu = A_*std::sqrt(R_/Bx);
        s.L = Bx;
        const scalar xs = 2*dlnIdt;
        s.dalphadlnI = -2*x/xs;
        s.dmudlnI = s.mu*(xdB/Bx)/xs;
    }
    else
    {
        const scalar u = std::log(nu);
        scalar lnI, dlnIdu;
        lnIDilute(u, lnI, dlnIdu);
        s.I = std::exp(lnI);
        s.x = nuS_ - nu;
        s.alpha = nu;
        s.mu = muInf_;
        s.L = 1;
        s.dalphadlnI = nu/dlnIdu;
        s.dmudlnI = 0;
    }

    return s;
}


Foam::scalar Foam::ektTheory::gap(const scalar I, label& nIter) const
{
    nIter = 0;

    if (!(I > 0))
    {
        return 0;
    }
    if (!(I < std::numeric_limits<double>::max()))
    {
        return nuS_;
    }

    const scalar lnIt = std::log(I);

    if (lnIt <= lnI40_)
    {
        return std::exp(solveDense(lnIt, nIter));
    }
    return nuS_ - std::exp(solveDilute(lnIt, nIter));
}


Foam::ektTheory::state Foam::ektTheory::evaluate(const scalar I) const
{
    state s;
    s.I = I;
    s.nIter = 0;

    if (!(I > 0))
    {
        // I = 0 (and, defensively, anything not positive): quasi-static
        scalar B0, xdB0;
        B(0.0, B0, xdB0);
        s.x = 0;
        s.alpha = nuS_;
        s.mu = muS_;
        s.L = B0;
        s.dmudlnI = 0;
        s.dalphadlnI = 0;
        return s;
    }

    if (!(I < std::numeric_limits<double>::max()))
    {
        s.x = nuS_;
        s.alpha = 0;
        s.mu = muInf_;
        s.L = 1;
        s.dmudlnI = 0;
        s.dalphadlnI = 0;
        return s;
    }

    const scalar lnIt = std::log(I);

    if (lnIt <= lnI40_)
    {
        const scalar t = solveDense(lnIt, s.nIter);
        const scalar x = std::exp(t);
        s.x = x;
        s.alpha = nuS_ - x;

        scalar Bx, xdB;
        B(x, Bx, xdB);
        s.mu = A_*std::sqrt(R_/Bx);
        s.L = Bx;

        // d ln I/d t = x S/2 (finite down to x = 0, where it is 1/2)
        scalar lnI, dlnIdt;
        lnIDense(t, lnI, dlnIdt);
        const scalar xs = 2*dlnIdt;
        s.dalphadlnI = -2*x/xs;
        s.dmudlnI = s.mu*(xdB/Bx)/xs;
    }
    else
    {
        const scalar u = solveDilute(lnIt, s.nIter);
        const scalar nu = std::exp(u);
        s.x = nuS_ - nu;
        s.alpha = nu;
        s.mu = muInf_;
        s.L = 1;

        scalar lnI, dlnIdu;
        lnIDilute(u, lnI, dlnIdu);
        s.dalphadlnI = nu/dlnIdu;
        s.dmudlnI = 0;
    }

    return s;
}


Foam::scalar Foam::ektTheory::mu(const scalar I) const
{
    return evaluate(I).mu;
}


Foam::scalar Foam::ektTheory::alpha(const scalar I) const
{
    return evaluate(I).alpha;
}


// ************************************************************************* //
