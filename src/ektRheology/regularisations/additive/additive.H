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
    Foam::granularRegularisations::additive

Description
    Additive regularisation (Chauchat & Medale 2014):
    \verbatim
        nu = tau/sqrt(gammaDot^2 + delta^2)
    \endverbatim
    tau/delta where gammaDot = 0; no cell is held at a limit.

Usage
    \verbatim
        regularisation  additive;
        delta           1e-3;    // [1/s], delta > 0 (required)
    \endverbatim

    Reference:
    \verbatim
        Chauchat, J., & Medale, M. (2014).
        A three-dimensional numerical model for dense granular flows
        based on the mu(I) rheology.  J. Comput. Phys. 256, 696-712.
    \endverbatim

SourceFiles
    additive.C

\*---------------------------------------------------------------------------*/

#ifndef granularRegularisations_additive_H
#define granularRegularisations_additive_H

#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularRegularisations
{

/*---------------------------------------------------------------------------*\
                       Class additive Declaration
\*---------------------------------------------------------------------------*/

class additive
:
    public granularRegularisation
{
    // Private data

        //- Strain-rate scale [1/s]
        scalar delta_;


public:

    //- Runtime type information
    TypeName("additive");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit additive(const dictionary& coeffs);


    //- Destructor
    virtual ~additive() = default;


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
