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
    Foam::muILaws::EKTtable

Description
    The mu(I) curve of extended kinetic theory (as EKTdirect) from a lookup
    table built in memory at start-up from ektTheory, following
    docs/tables.md exactly (see logHermiteTable):

    - axis s = ln I over [I_min, I_max], split into segments at
      I_freeze = I(0.49) (mu has a slope jump there) and I_dense = I(0.4)
      (nu(I) is C1 only) where they fall inside the range;
    - per segment uniform nodes, each with mu, d mu/d s, alpha and
      d alpha/d s from the theory (exact derivatives; one-sided at the
      breakpoints);
    - cubic Hermite interpolation in s, O(1) index;
    - per segment the fewest nodes (doubling, then bisection on the node
      count) whose max relative error in mu and in alpha, measured against
      direct evaluation on the check grid of logHermiteTable (11 points
      per interval, t = k/12) plus the segment ends, is <= tolerance.  The measured
      errors are printed at start-up and by ektEval; a tolerance that
      cannot be met with 2^20 intervals is a fatal error.

    Below I_min: asymptote (the theory's I^2 law towards (mu_s, nu_s); I = 0
    gives exactly (mu_s, nu_s)) or clamp; above I_max: the I_max values.
    Cells outside [I_min, I_max] are counted and reported at write time.

Usage
    In granularMuICoeffs:
    \verbatim
        law         EKTtable;
        e_n         0.7;        // normal restitution [-], 0 < e_n <= 1
        mu_p        0.5;        // interparticle friction [-], mu_p >= 0
        tolerance   1e-8;       // max relative error in mu and alpha [-],
                                // 1e-13 <= tolerance <= 1e-2 (default 1e-8)
        I_min       1e-8;       // table start [-], > 0 (default 1e-8)
        I_max       10;         // table end [-], > I_min (default 10)
        belowRange  asymptote;  // below I_min: asymptote | clamp
                                // (default asymptote)
    \endverbatim
    e_n and mu_p are required, the rest optional.  Start-up cost: about
    0.1 s at tolerance 1e-8.

SourceFiles
    EKTtable.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_EKTtable_H
#define muILaws_EKTtable_H

#include "tabulatedMuILaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                          Class EKTtable Declaration
\*---------------------------------------------------------------------------*/

class EKTtable
:
    public tabulatedMuILaw
{
    // Private data

        //- Max relative error in mu and alpha
        scalar tolerance_;

        //- Build time [s]
        scalar buildTime_;


    // Private Member Functions

        //- Build the table from the theory
        static logHermiteTable build
        (
            const ektTheory& theory,
            const scalar Imin,
            const scalar Imax,
            const logHermiteTable::belowPolicy below,
            const scalar tolerance
        );


public:

    //- Runtime type information
    TypeName("EKTtable");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit EKTtable(const dictionary& coeffs);


    //- Destructor
    virtual ~EKTtable() = default;


    // Member Functions

        virtual const word& lawName() const
        {
            return typeName;
        }

        virtual void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace muILaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
