// The pressure correction, read from the PIMPLE dictionary at every step:
//
//   pressureCorrection  projection;   // default
//   pressureCorrection  diagonal;     // interFoam's own
//
// diagonal (interFoam): the corrector moves the velocity by -grad(p)/A, A the diagonal of the
// whole momentum matrix. Where the viscosity is large (static zones at the cap) A is the
// viscous term, dx^2 smaller than the implicit predictor's response to a smooth pressure: the
// corrector's pressure overshoots the predictor and the deposit's pressure oscillates
// (docs/rest.md). Without the predictor it lags the viscous coupling by a step instead.
//
// projection: an incremental pressure projection (Chorin-Temam, as in Gerris): the implicit
// predictor carries the whole viscous operator with the old pressure, and the corrector moves
// the velocity by the pressure increment times dt/rho, the time derivative's diagonal alone:
// stable at any viscosity, no viscous time-step lag. It needs the predictor.

const Enum<pressureCorrectionType> pressureCorrectionNames
({
    { pressureCorrectionType::projection, "projection" },
    { pressureCorrectionType::diagonal, "diagonal" },
});

const pressureCorrectionType pressureCorrection
(
    pressureCorrectionNames.getOrDefault
    (
        "pressureCorrection",
        pimple.dict(),
        pressureCorrectionType::projection
    )
);

const bool projection = (pressureCorrection == pressureCorrectionType::projection);

if (projection && !pimple.momentumPredictor())
{
    FatalIOErrorInFunction(pimple.dict())
        << "pressureCorrection projection needs momentumPredictor yes in "
        << pimple.dict().name() << ": without the predictor the viscous terms are never"
        << " solved. Set momentumPredictor yes, or pressureCorrection diagonal (interFoam's"
        << " own correction)." << exit(FatalIOError);
}
