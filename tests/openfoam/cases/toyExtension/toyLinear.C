// A newcomer's mu(I) law in their own file: mu = mu_0 + k I.
// Nothing outside this file is edited: the law registers itself (its name
// and its keywords) when the library is loaded with libs (...).

#include "muILaw.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class toyLinear
:
    public muILaw
{
    scalar mu0_;
    scalar k_;

public:

    TypeName("toyLinear");

    explicit toyLinear(const dictionary& coeffs)
    :
        muILaw(coeffs),
        mu0_
        (
            ektIO::getScalar
            (
                coeffs, "mu_0", dimless, ektIO::range::gt(0),
                "toyLinear: mu at I = 0 [-]"
            )
        ),
        k_
        (
            ektIO::getScalar
            (
                coeffs, "k", dimless, ektIO::range::ge(0),
                "toyLinear: slope d mu/d I [-]"
            )
        )
    {}

    virtual const word& lawName() const { return typeName; }
    virtual bool hasAlpha() const { return false; }
    virtual scalar muStatic() const { return mu0_; }
    virtual scalar mu(const scalar I) const { return mu0_ + k_*I; }
    virtual scalar dmudlnI(const scalar I) const { return k_*I; }

    virtual void writeInfo(Ostream& os) const
    {
        os  << typeName << ": mu_0 " << mu0_ << ", k " << k_;
    }
};

defineTypeNameAndDebug(toyLinear, 0);
addToRunTimeSelectionTable(muILaw, toyLinear, dictionary);
addMuILawKeywords(toyLinear, {"mu_0", "k"});

} // End namespace Foam
