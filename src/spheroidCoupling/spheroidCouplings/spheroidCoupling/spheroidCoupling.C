#include "spheroidCoupling.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(spheroidCoupling, 0);
    defineRunTimeSelectionTable(spheroidCoupling, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidCoupling::spheroidCoupling
(
    const dictionary& dict,
    const spheroidCouplingContext& ctx
)
:
    dict_(dict),
    mass_(ctx.params.vertexMass),
    numShell_(ctx.numShell)
{}


// ************************************************************************* //
