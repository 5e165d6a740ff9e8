// The body force of this time step: the uniform part, plus the spheroid's
// (which advances the spheroid over the step with U = u^n held)
fB.primitiveFieldRef() = uniformBodyForce.value();
fB.correctBoundaryConditions();

if (spheroid)
{
    spheroid->correct(U, fB);
    if (dragCoeff)
    {
        spheroid->dragCoefficient(dragCoeff.ref());
    }
    if (wallFilmCoeff)
    {
        spheroid->wallFilmCoefficient
        (
            U, wallFilmCoeff.ref(), wallFilmSource.ref()
        );
    }

    if (nuMix)
    {
        spheroid->indicator(spheroidIndicator.ref());
        nuMix.ref() =
            laminarTransport.nu()
           *(1 + (spheroid->viscosityRatio() - 1)*spheroidIndicator());
    }
}
