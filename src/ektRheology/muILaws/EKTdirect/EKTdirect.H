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
    Foam::muILaws::EKTdirect

Description
    The mu(I) curve of extended kinetic theory (Berzi & Vescovi 2015)
    evaluated directly in every cell: the inverse mapping I -> (mu, alpha, L)
    of ektTheory, a bracketed Newton solve per value (3-5 steps), exact to
    the rounding of ln I.

    \verbatim
        mu(I)    = A (R/B(nu(I)))^(1/2)    stress ratio, mu_s at I = 0,
                                           mu_inf = A R^(1/2) for I >= I(0.49)
        alpha(I) = nu(I)                   volume fraction, nu_s at I = 0
        L(I)     = B(nu(I))                correlation length / d
    \endverbatim
    with the constants and the bracket B of ektTheory (docs/theory.md).  Above I(0.4) the dense-limit
    formulas are continued (mu = mu_inf, nu ~ 1/I): an extrapolation.

Usage
    In granularMuICoeffs:
    \verbatim
        law     EKTdirect;
        e_n     0.7;    // normal restitution [-], 0 < e_n <= 1
        mu_p    0.5;    // interparticle friction [-], mu_p >= 0
    \endverbatim
    Both keywords are required.  The effective restitution
    e = e_n - 1.5 mu_p exp(-3 mu_p) must satisfy 0 < e < 1 (e = 1 for
    e_n = 1, mu_p = 0 has no dissipation: rejected).

    Reference:
    \verbatim
        Berzi, D., & Vescovi, D. (2015). Physics of Fluids 27, 013302.
        doi:10.1063/1.4905461
    \endverbatim

SourceFiles
    EKTdirect.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_EKTdirect_H
#define muILaws_EKTdirect_H

#include "muILaw.H"
#include "ektTheory.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                          Class EKTdirect Declaration
\*---------------------------------------------------------------------------*/

class EKTdirect
:
    public muILaw
{
    // Private data

        //- The theory, constants computed once
        ektTheory theory_;


public:

    //- Runtime type information
    TypeName("EKTdirect");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit EKTdirect(const dictionary& coeffs);


    // Static Member Functions

        //- Read e_n and mu_p (range-checked, with the effective restitution)
        //- and construct the theory: the one reader of the material of
        //- every EKT law
        static ektTheory readTheory(const dictionary& coeffs);


    //- Destructor
    virtual ~EKTdirect() = default;


    // Member Functions

        //- The theory
        virtual const ektTheory* theory() const
        {
            return &theory_;
        }

        virtual const word& lawName() const
        {
            return typeName;
        }

        virtual bool hasAlpha() const
        {
            return true;
        }

        virtual bool hasCorrelationLength() const
        {
            return true;
        }

        virtual scalar muStatic() const
        {
            return theory_.mu_s();
        }

        virtual scalar mu(const scalar I) const
        {
            return theory_.evaluate(I).mu;
        }

        virtual scalar alpha(const scalar I) const
        {
            return theory_.evaluate(I).alpha;
        }

        virtual scalar correlationLength(const scalar I) const
        {
            return theory_.evaluate(I).L;
        }

        virtual scalar dmudlnI(const scalar I) const
        {
            return theory_.evaluate(I).dmudlnI;
        }

        virtual scalar dalphadlnI(const scalar I) const
        {
            return theory_.evaluate(I).dalphadlnI;
        }

        virtual void evaluate
        (
            const UList<scalar>& I,
            UList<scalar>& mu,
            UList<scalar>* alphaPtr = nullptr,
            UList<scalar>* LPtr = nullptr
        ) const;

        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace muILaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
