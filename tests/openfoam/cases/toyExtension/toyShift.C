// A newcomer's regularisation in their own file: nu = tau/(gammaDot + g0),
// never above tau/g0.  Registers itself like the toy law.

#include "granularRegularisation.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{

class toyShift
:
    public granularRegularisation
{
    scalar g0_;

public:

    TypeName("toyShift");

    explicit toyShift(const dictionary& coeffs)
    :
        granularRegularisation(coeffs),
        g0_
        (
            ektIO::getScalar
            (
                coeffs, "gammaDot0", dimensionSet(0, 0, -1, 0, 0),
                ektIO::range::gt(0), "toyShift: strain-rate shift [1/s]"
            )
        )
    {}

    virtual void nu
    (
        const UList<scalar>& tau,
        const UList<scalar>& gammaDot,
        UList<scalar>& nu,
        label&,
        label&
    ) const
    {
        forAll(tau, i)
        {
            nu[i] = tau[i]/(gammaDot[i] + g0_);
        }
    }
};

defineTypeNameAndDebug(toyShift, 0);
addToRunTimeSelectionTable(granularRegularisation, toyShift, dictionary);
addRegularisationKeywords(toyShift, {"gammaDot0"});

} // End namespace Foam
