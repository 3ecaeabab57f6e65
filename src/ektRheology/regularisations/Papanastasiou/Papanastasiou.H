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
    Foam::granularRegularisations::Papanastasiou

Description
    Exponential regularisation (Papanastasiou 1987):
    \verbatim
        nu = tau (1 - exp(-m gammaDot))/gammaDot  -> m tau as gammaDot -> 0
    \endverbatim
    evaluated as tau m (-expm1(-z)/z), z = m gammaDot, with the series
    1 - z/2 below z = 1e-8: no 0/0 and no cancellation.  No cell is held
    at a limit.

Usage
    \verbatim
        regularisation  Papanastasiou;
        m               1e3;     // [s], m > 0 (required)
    \endverbatim

    Reference:
    \verbatim
        Papanastasiou, T. C. (1987).
        J. Rheol. 31, 385-404.  doi:10.1122/1.549926
    \endverbatim

SourceFiles
    Papanastasiou.C

\*---------------------------------------------------------------------------*/

#ifndef granularRegularisations_Papanastasiou_H
#define granularRegularisations_Papanastasiou_H

#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{

/*---------------------------------------------------------------------------*\
                  Class Papanastasiou Declaration
\*---------------------------------------------------------------------------*/

class Papanastasiou
:
    public granularRegularisation
{
    // Private data

        //- Time scale [s]
        scalar m_;


public:

    //- Runtime type information
    TypeName("Papanastasiou");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit Papanastasiou(const dictionary& coeffs);


    //- Destructor
    virtual ~Papanastasiou() = default;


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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularRegularisations
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
