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


Namespace
    Foam::granularRegularisations

Description
    A namespace for the regularisations of ektFoam.

Class
    Foam::granularRegularisation

Description
    Abstract base class of the regularisation of the mu(I) viscosity
    nu = mu p/(rho gammaDot) as the strain rate gammaDot -> 0, where it
    diverges.  With tau = mu(I) p/rho [m2/s2] (p the granular pressure in
    Pa, rho the bulk density) a regularisation maps (tau, gammaDot) to nu:
    \verbatim
        none            nu = tau/gammaDot                 (none.H)
        cap             nu = min(max(tau/gammaDot, nuMin), nuMax)
        additive        nu = tau/sqrt(gammaDot^2 + delta^2)
        Papanastasiou   nu = tau (1 - exp(-m gammaDot))/gammaDot
    \endverbatim
    The inertial number I itself is always formed with the unregularised
    gammaDot.

    Regularisations are selected at run time by the keyword
    \c regularisation of granularMuICoeffs, like the mu(I) laws: small and
    stateless, one virtual call per list of cells (the per-cell loop inside
    a type is branch-free).  Cells held at a limit are counted (nUpper:
    the cap, or nuLimit for none; nLower: the floor of cap); granularMuI
    reports the counts at write time with writeCounts().

    Adding a regularisation (in the library or in a user's library loaded
    with libs (...)): derive from granularRegularisation, TypeName("name"),
    a constructor from (const dictionary& coeffs) that reads its keywords,
    nu() and writeInfo(); in the .C file addToRunTimeSelectionTable
    (granularRegularisation, X, dictionary) and
    addRegularisationKeywords(X, {"key1", "key2"}).  No switch elsewhere.

Usage
    In granularMuICoeffs:
    \verbatim
        regularisation  cap;     // none | cap | additive | Papanastasiou
        nuMax           1e2;     // cap: [m2/s], nuMax > nuMin
        nuMin           1e-6;    // cap: [m2/s], nuMin > 0
        // additive:      delta 1e-3;   // [1/s], delta > 0
        // Papanastasiou: m 1e3;        // [s], m > 0
    \endverbatim
    \c regularisation is required, and so are the keywords of the chosen
    type (and only those: the others are unknown keywords then).

SourceFiles
    granularRegularisation.C
    granularRegularisationNew.C

\*---------------------------------------------------------------------------*/

#ifndef granularRegularisation_H
#define granularRegularisation_H

#include "dictionary.H"
#include "scalarField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "ektDictionaryIO.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class granularRegularisation Declaration
\*---------------------------------------------------------------------------*/

class granularRegularisation
{
public:

    //- The keyword that selects the regularisation, and the family name
    //- of its types in the keyword registry (ektIO::keywordTable); a
    //- function, not a static object: the registry is filled during static
    //- initialisation
    static word keyword()
    {
        return "regularisation";
    }


    //- Runtime type information
    TypeName("granularRegularisation");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            granularRegularisation,
            dictionary,
            (
                const dictionary& coeffs
            ),
            (coeffs)
        );


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit granularRegularisation(const dictionary& coeffs);

        //- No copy construct
        granularRegularisation(const granularRegularisation&) = delete;

        //- No copy assignment
        void operator=(const granularRegularisation&) = delete;


    // Selectors

        //- The type named by the keyword regularisation of coeffs, checked
        //- against the registered types (FatalIOError listing them)
        static word readName(const dictionary& coeffs);

        //- Construct the (checked) type regName from coeffs
        static autoPtr<granularRegularisation> New
        (
            const word& regName,
            const dictionary& coeffs
        );

        //- The legal type names
        static wordList names();

        //- The keywords type regName reads, "regularisation" included
        //- (FatalError if it registered none)
        static wordList keywords(const word& regName);


    //- Destructor
    virtual ~granularRegularisation() = default;


    // Member Functions

        //- nu from tau = mu p/rho [m2/s2] and gammaDot >= 0 [1/s] (nu may
        //- alias tau), adding the cells held at the upper limit to nUpper
        //- and those at the lower limit to nLower
        virtual void nu
        (
            const UList<scalar>& tau,
            const UList<scalar>& gammaDot,
            UList<scalar>& nu,
            label& nUpper,
            label& nLower
        ) const = 0;

        //- One-line description: "regularisation <type>" and the
        //- coefficients
        virtual void writeInfo(Ostream& os) const;

        //- The write-time report of the counts summed over processors
        //- (default: only the type, for types that hold no cell at a limit)
        virtual void writeCounts
        (
            Ostream& os,
            const label nUpper,
            const label nLower
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Register the keywords the regularisation Type reads besides
//- "regularisation" (a C++11 initializer list, may be empty: {})
#define addRegularisationKeywords(Type, ...)                                  \
    static ::Foam::ektIO::addKeywords add##Type##RegularisationKeywords_      \
    (                                                                         \
        ::Foam::granularRegularisation::keyword(),                            \
        Type::typeName_(),                                                    \
        ::Foam::wordList(__VA_ARGS__)                                         \
    )

#endif

// ************************************************************************* //
