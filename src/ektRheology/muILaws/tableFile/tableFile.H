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
    Foam::muILaws::tableFile

Description
    A mu(I), alpha(I) curve read from a table file written by the Python
    tools (`ektfoam table`): the structure and interpolation of
    docs/tables.md (segments uniform in s = ln I, cubic Hermite with exact
    node slopes, O(1) lookup), evaluated by the same logHermiteTable as the
    law EKTtable, so Python's Table.mu(I) and this law agree to rounding.

    The file is an OpenFOAM dictionary.  Loading it checks, and fails with
    a FatalIOError naming the file and the entry:
    - formatRevision (1) and interpolation (cubicHermiteLnI), the
      constants of the format below;
    - law EKT: the case's e_n and mu_p equal the table's (both printed on
      a mismatch), every node equals the C++ theory (1e-12 relative), and
      the table's error, re-measured on the check grid of docs/tables.md
      (logHermiteTable::checkPoint: 11 points per interval plus the nodes) against the C++ theory, is
      within the table's tolerance: an edited or foreign table is refused;
    - law user (a user's curve, e.g. DEM data converted from CSV): finite
      values, mu > 0 non-decreasing, alpha non-increasing;
    - contiguous segments, consistent node count, range and list sizes.

    Out of range: the file's belowRange (asymptote: the I^2 approach to
    (mu_s, alpha_s); clamp) and aboveRange (clamp); cells outside
    [I_min, I_max] are counted and reported at write time by the model.

Usage
    In granularMuICoeffs:
    \verbatim
        law         tableFile;
        file        "<constant>/ektTable";  // written by ektfoam table
        e_n         0.7;    // required for EKT tables: must match the file
        mu_p        0.5;    // idem
    \endverbatim
    Relative file names are relative to the case folder.  Make one with
    \verbatim
        ektfoam table --e-n 0.7 --mu-p 0.5 --tolerance 1e-8 \
            --output constant/ektTable
        ektfoam table --csv dem.csv --tolerance 1e-4 --output constant/ektTable
    \endverbatim

SourceFiles
    tableFile.C

\*---------------------------------------------------------------------------*/

#ifndef muILaws_tableFile_H
#define muILaws_tableFile_H

#include "tabulatedMuILaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace muILaws
{

/*---------------------------------------------------------------------------*\
                          Class tableFile Declaration
\*---------------------------------------------------------------------------*/

class tableFile
:
    public tabulatedMuILaw
{
    // Private data

        //- The table file (expanded)
        fileName file_;

        //- The table's law: EKT or user
        word tableLaw_;

        //- Tolerance the table was made for
        scalar tolerance_;


    // Private Member Functions

        //- The table file named by 'file' (case-relative), which must exist
        static fileName locate(const dictionary& coeffs);

        //- formatRevision, interpolation, law, tolerance, hasAlpha
        void readHeader(const dictionary& tab);

        //- The case's e_n, mu_p equal the table's (EKT table), or are
        //- absent (user table)
        void checkMaterial(const dictionary& coeffs, const dictionary& tab);

        //- belowRange (returned) and aboveRange
        logHermiteTable::belowPolicy readPolicies(const dictionary& tab) const;

        //- One segment sub-dictionary, its values checked monotone
        logHermiteTable::segment readSegment(const dictionary& sd) const;

        //- All segments, checked contiguous and against nNodes
        List<logHermiteTable::segment> readSegments
        (
            const dictionary& tab
        ) const;

        //- I_min, I_max against the axis; mu_s, alpha_s read and checked
        void checkRange
        (
            const dictionary& tab,
            const List<logHermiteTable::segment>& segments,
            scalar& muS,
            scalar& alphaS
        ) const;

        //- EKT table: mu_s, alpha_s and every node equal to the C++ theory,
        //- the error re-measured on the check grid within the tolerance
        //- (stored in the segments)
        void certify
        (
            const dictionary& tab,
            List<logHermiteTable::segment>& segments,
            const scalar muS,
            const scalar alphaS
        ) const;

        //- Read, check and build the table from the file
        void load(const dictionary& coeffs);


public:

    // The file format (docs/tables.md; the Python writer is
    // ektfoam.tables.io, pinned by tests/openfoam/test_table_format_cross.py)

        //- The format revision this library reads
        static const label formatRevision;

        //- The interpolation keyword's only legal value
        static const word interpolation;

        //- Legal values of the file's law: EKT user
        static wordList tableLaws();

        //- Legal values of aboveRange: clamp
        static wordList abovePolicies();

        //- Required top-level keywords (besides segment0 ...)
        static wordList headerKeywords();

        //- Optional top-level keywords it reads
        static wordList optionalKeywords();

        //- Top-level keywords written by Python and not read here
        static wordList ignoredKeywords();

        //- The keywords of every segment sub-dictionary
        static wordList segmentKeywords();


    //- Runtime type information
    TypeName("tableFile");


    // Constructors

        //- Construct from the granularMuICoeffs dictionary
        explicit tableFile(const dictionary& coeffs);


    //- Destructor
    virtual ~tableFile() = default;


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
