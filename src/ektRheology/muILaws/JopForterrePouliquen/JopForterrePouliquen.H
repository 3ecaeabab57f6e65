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
    Foam::muILaws::JopForterrePouliquen

Description
    The mu(I) law of Jop, Forterre & Pouliquen (2006), with the optional
    high-I term of Barker & Gray (2017, eq. 6.2) that makes it well posed at
    large I (mu_inf > 0):
    \verbatim
        mu(I) = (mu_s I_0 + mu_2 I + mu_inf I^2)/(I + I_0)
              = mu_s + (mu_2 - mu_s) I/(I + I_0)     (mu_inf = 0; mu(0) = mu_s)
        d mu/d ln I = I ((mu_2 - mu_s) I_0 + mu_inf I (I + 2 I_0))/(I + I_0)^2
    \endverbatim
    With lowIRegularisation BarkerGray the low-I branch of Barker & Gray
    (2017) is joined to it C1 (see lowIBarkerGray; the search for the
    well-posed window ends at I = searchEndI = 1e3).
    The law defines no volume fraction and no correlation length: the
    viscosity model refuses writeFields (alpha) and (L) with this law at
    read time (no placeholder value is ever written).

Usage
    In granularMuICoeffs:
    \verbatim
        law     JopForterrePouliquen;
        mu_s    0.38;     // static friction coefficient [-], mu_s > 0
        mu_2    0.64;     // limiting friction coefficient [-], mu_2 > mu_s
        I_0     0.279;    // inertial number scale [-], I_0 > 0
        mu_inf  0;        // optional: high-I term [-], 0 ... 1 (default 0)
    \endverbatim
    mu_s, mu_2 and I_0 are required (glass beads values of the reference
    shown).  OpenFOAM-muI's muIreg is this law with mu_inf and
    lowIRegularisation BarkerGray.

    Reference:
    \verbatim
        Jop, P., Forterre, Y., & Pouliquen, O. (2006).
        A constitutive law for dense granular flows.
        Nature, 441, 727-730.  doi:10.1038/nature04801
        Barker, T., & Gray, J. M. N. T. (2017).  Partial regularisation of
        the incompressible mu(I)-rheology for granular flow.
        J. Fluid Mech. 828, 5-32.  doi:10.1017/jfm.2017.428
    \endverbatim

SourceFiles
    JopForterrePouliquen.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_JopForterrePouliquen_H
#define muILaws_JopForterrePouliquen_H

#include "muILaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                     Class JopForterrePouliquen Declaration
\*---------------------------------------------------------------------------*/

class JopForterrePouliquen
:
    public muILaw
{
    // Private data

        //- Static friction coefficient
        scalar muS_;

        //- Limiting friction coefficient
        scalar mu2_;

        //- Inertial number scale
        scalar I0_;

        //- High-I term of Barker & Gray (2017) (0: the law of Jop et al.)
        scalar muInf_;


public:

    //- Runtime type information
    TypeName("JopForterrePouliquen");

    //- Upper end of the search for the well-posed window (BarkerGray)
    static const scalar searchEndI;

    //- What mu_inf is and why it is at most 1 (the read-time message)
    static const char* const meaningMuInf;


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit JopForterrePouliquen(const dictionary& coeffs);


    //- Destructor
    virtual ~JopForterrePouliquen() = default;


    // Member Functions

        virtual const word& lawName() const
        {
            return typeName;
        }

        virtual bool hasAlpha() const
        {
            return false;
        }

        virtual scalar muStatic() const
        {
            return muS_;
        }

        //- mu = mu_s + (mu_2 - mu_s + mu_inf I) I/(I + I_0), written above
        //- I = 1e150 (where (..) I would overflow, SIGFPE) as
        //- mu_s + (mu_2 - mu_s + mu_inf I) r, r = I/(I + I_0) in [0, 1]: no
        //- product larger than mu_inf I <= I (mu_inf <= 1), so finite for
        //- every I up to the largest double (the kernel's I -> inf); below,
        //- the form as always (bit for bit)
        virtual scalar mu(const scalar I) const
        {
            return
                (I < 1e150)
              ? muS_ + ((mu2_ - muS_) + muInf_*I)*I/(I + I0_)
              : muS_ + ((mu2_ - muS_) + muInf_*I)*(I/(I + I0_));
        }

        //- The derivative; above I = 1e100 (where I^3 would overflow) as
        //- r ((mu_2 - mu_s)(1 - r) + mu_inf (I + I_0 r))
        virtual scalar dmudlnI(const scalar I) const
        {
            const scalar den = I + I0_;
            if (I < 1e100)
            {
                return
                    I*((mu2_ - muS_)*I0_ + muInf_*I*(I + 2*I0_))/(den*den);
            }
            const scalar r = I/den;
            return r*((mu2_ - muS_)*(I0_/den) + muInf_*(I + I0_*r));
        }

        //- searchEndI: the law is defined for every I >= 0
        virtual scalar wellPosedSearchEnd() const
        {
            return searchEndI;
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
