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
    Foam::granularRegularisations::cap

Description
    Viscosity cap (Lagree, Staron & Popinet 2011) with a floor:
    \verbatim
        nu = min(max(tau/gammaDot, nuMin), nuMax)
    \endverbatim
    nuMax where gammaDot = 0.  The cells at nuMax and at nuMin are counted
    and reported at write time.

Usage
    \verbatim
        regularisation  cap;
        nuMax           1e2;     // [m2/s], nuMax > nuMin
        nuMin           1e-6;    // [m2/s], nuMin > 0
    \endverbatim
    Both keywords are required.

    Reference:
    \verbatim
        Lagree, P.-Y., Staron, L., & Popinet, S. (2011).
        J. Fluid Mech. 686, 378-408.  doi:10.1017/jfm.2011.335
    \endverbatim

SourceFiles
    cap.C

\*---------------------------------------------------------------------------*/

#ifndef granularRegularisations_cap_H
#define granularRegularisations_cap_H

#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{

/*---------------------------------------------------------------------------*\
                             Class cap Declaration
\*---------------------------------------------------------------------------*/

class cap
:
    public granularRegularisation
{
    // Private data

        //- Viscosity floor [m2/s]
        scalar nuMin_;

        //- Viscosity cap [m2/s]
        scalar nuMax_;


public:

    //- Runtime type information
    TypeName("cap");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit cap(const dictionary& coeffs);


    //- Destructor
    virtual ~cap() = default;


    // Member Functions

        virtual void nu
        (
            const UList<scalar>& tau,
            const UList<scalar>& gammaDot,
            UList<scalar>& nu,
            label& nUpper,
            label& nLower
        ) const;

        virtual void writeInfo(Ostream& os) const;

        virtual void writeCounts
        (
            Ostream& os,
            const label nUpper,
            const label nLower
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularRegularisations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
