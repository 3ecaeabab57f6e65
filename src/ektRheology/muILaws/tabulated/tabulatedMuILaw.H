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
    Foam::muILaws::tabulatedMuILaw

Description
    Common base of the laws evaluated from a logHermiteTable (EKTtable, built
    in memory; tableFile, read from a file written by Python): the per-value
    and per-field evaluation, the derivatives and the out-of-range counts,
    written once. A derived law fills table_ (and theory_ for an EKT curve,
    which gives the correlation length L from the tabulated alpha) in its
    constructor.

SourceFiles
    tabulatedMuILaw.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_tabulatedMuILaw_H
#define muILaws_tabulatedMuILaw_H

#include "muILaw.H"
#include "ektTheory.H"
#include "logHermiteTable.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                       Class tabulatedMuILaw Declaration
\*---------------------------------------------------------------------------*/

class tabulatedMuILaw
:
    public muILaw
{
protected:

    // Protected data

        //- The table
        logHermiteTable table_;

        //- The theory of an EKT curve (L from alpha); empty for a user curve
        autoPtr<ektTheory> theory_;

        //- Does the table carry alpha(I)?
        bool hasAlpha_;


public:

    // Constructors

        //- Construct from the granularMuICoeffs dictionary (empty table)
        explicit tabulatedMuILaw(const dictionary& coeffs);


    //- Destructor
    virtual ~tabulatedMuILaw() = default;


    // Member Functions

        //- The table
        const logHermiteTable& table() const
        {
            return table_;
        }

        virtual bool hasAlpha() const
        {
            return hasAlpha_;
        }

        virtual bool hasCorrelationLength() const
        {
            return theory_.valid();
        }

        //- The theory of an EKT table, nullptr for a user's curve
        virtual const ektTheory* theory() const
        {
            return theory_.get();
        }

        virtual bool hasRange() const
        {
            return true;
        }

        //- mu at I = 0 as the table gives it (mu_s under belowRange asymptote)
        virtual scalar muStatic() const
        {
            return table_.mu(0);
        }

        virtual scalar mu(const scalar I) const
        {
            return table_.mu(I);
        }

        virtual scalar alpha(const scalar I) const;

        virtual scalar correlationLength(const scalar I) const;

        virtual scalar dmudlnI(const scalar I) const;

        virtual scalar dalphadlnI(const scalar I) const;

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
            table_.countOutOfRange(I, nBelow, nAbove);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace muILaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
