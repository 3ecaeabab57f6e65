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
    Foam::muILaws

Description
    A namespace for the mu(I) curves of ektFoam.

Class
    Foam::muILaw

Description
    Abstract base class of a mu(I) curve: given the inertial number I, the
    stress ratio mu = s/p and, when the law defines it, the volume fraction
    alpha(I) and the correlation length L(I)/d.

    Laws are selected at run time by the keyword \c law of the
    granularMuICoeffs dictionary (see granularMuI).  Each law registers the
    keywords it reads with addMuILawKeywords (in the registry of
    ektDictionaryIO, family "law"), so that the viscosity model can reject
    any keyword no part of it reads (a misspelt keyword must never be
    silently ignored).

    A law built on extended kinetic theory exposes it through theory()
    (the constants e_n, mu_p, nu_s, I_freeze ...); other laws return
    nullptr.  Code that needs the theory (the low-I branch, output of L)
    asks for it instead of testing the law's type.

    Evaluation comes in two forms: per value (virtual, used by ektEval and
    tests) and per field, evaluate(I, mu, alpha, L), one virtual call for a
    whole list of cells; laws override it with a non-virtual inner loop.

    Laws without a volume fraction (hasAlpha() false) or a correlation
    length (hasCorrelationLength() false) raise a FatalError if one is
    asked for; the viscosity model refuses writeFields (alpha) or (L) for
    them at read time.  No law returns NaN.

    Adding a law (in the library or in a user's library loaded with
    libs (...)): derive from muILaw, TypeName("name"), a constructor from
    (const dictionary& coeffs), and in the .C file
    addToRunTimeSelectionTable(muILaw, X, dictionary) and
    addMuILawKeywords(X, {"key1", "key2"}).  No switch elsewhere.

SourceFiles
    muILaw.C
    muILawNew.C

\*---------------------------------------------------------------------------*/

#ifndef muILaw_H
#define muILaw_H

#include "dictionary.H"
#include "scalarField.H"
#include "runTimeSelectionTables.H"
#include "HashTable.H"
#include "HashSet.H"
#include "autoPtr.H"
#include "ektDictionaryIO.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class ektTheory;

/*---------------------------------------------------------------------------*\
                           Class muILaw Declaration
\*---------------------------------------------------------------------------*/

class muILaw
{
public:

    //- The keyword that selects the law, and the family name of the laws
    //- in the keyword registry (a function: the registry is filled during
    //- static initialisation)
    static word keyword()
    {
        return "law";
    }


    //- Runtime type information
    TypeName("muILaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            muILaw,
            dictionary,
            (
                const dictionary& coeffs
            ),
            (coeffs)
        );


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit muILaw(const dictionary& coeffs);

        //- No copy construct
        muILaw(const muILaw&) = delete;

        //- No copy assignment
        void operator=(const muILaw&) = delete;


    // Selectors

        //- The law named by the keyword \c law of coeffs, checked against
        //- the registered laws (FatalIOError listing them)
        static word readName(const dictionary& coeffs);

        //- Construct the (checked) law lawName from coeffs
        static autoPtr<muILaw> New
        (
            const word& lawName,
            const dictionary& coeffs
        );

        //- Select the law named by the keyword \c law of coeffs
        static autoPtr<muILaw> New(const dictionary& coeffs);

        //- The legal law names
        static wordList names();

        //- The keywords read by law lawName (FatalError if unknown)
        static const wordList& keywords(const word& lawName);


    //- Destructor
    virtual ~muILaw() = default;


    // Member Functions

        //- The law's name (its TypeName)
        virtual const word& lawName() const = 0;

        //- Does the law define alpha(I)?
        virtual bool hasAlpha() const = 0;

        //- Does the law define the correlation length L(I)?
        virtual bool hasCorrelationLength() const
        {
            return false;
        }

        //- Stress ratio at I = 0 (the quasi-static, yield value)
        virtual scalar muStatic() const = 0;

        //- The extended kinetic theory the law is built from, nullptr for
        //- a law that is not (a closed form, a user's table)
        virtual const ektTheory* theory() const
        {
            return nullptr;
        }

        //- Upper end of the search for the well-posed window of
        //- lowIRegularisation BarkerGray: I_freeze for a law with a
        //- theory, a closed form's own bound (JopForterrePouliquen), 0 for
        //- a law the low-I branch cannot be joined to (a user's table)
        virtual scalar wellPosedSearchEnd() const;


        // Per value

            //- Stress ratio mu(I)
            virtual scalar mu(const scalar I) const = 0;

            //- Volume fraction alpha(I); FatalError if !hasAlpha()
            virtual scalar alpha(const scalar I) const;

            //- Correlation length L(I)/d; FatalError if not defined
            virtual scalar correlationLength(const scalar I) const;

            //- d mu/d ln I
            virtual scalar dmudlnI(const scalar I) const = 0;

            //- d alpha/d ln I; FatalError if !hasAlpha()
            virtual scalar dalphadlnI(const scalar I) const;


        // Per field

            //- mu (and, where the pointers are set, alpha and L) of a list
            //- of inertial numbers; default: loops over the per-value
            //- functions
            virtual void evaluate
            (
                const UList<scalar>& I,
                UList<scalar>& mu,
                UList<scalar>* alphaPtr = nullptr,
                UList<scalar>* LPtr = nullptr
            ) const;

            //- Count the values below and above the law's valid (tabulated)
            //- range; 0 for laws valid for all I >= 0
            virtual void countOutOfRange
            (
                const UList<scalar>& I,
                label& nBelow,
                label& nAbove
            ) const;

            //- Does the law have a finite valid range (a table)?
            virtual bool hasRange() const
            {
                return false;
            }


        // Output

            //- One-line description with the constants (for Info, ektEval)
            virtual void writeInfo(Ostream& os) const = 0;

        //- FatalError for a quantity the law does not define
        void undefined(const char* what) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Register the keywords the law Type reads (a C++11 initializer list)
#define addMuILawKeywords(Type, ...)                                          \
    static ::Foam::ektIO::addKeywords add##Type##MuILawKeywords_              \
    (                                                                         \
        ::Foam::muILaw::keyword(),                                            \
        Type::typeName_(),                                                    \
        ::Foam::wordList(__VA_ARGS__)                                         \
    )

#endif

// ************************************************************************* //
