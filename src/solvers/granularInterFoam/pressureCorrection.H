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

// The face coupling of the projection, read from the PIMPLE dictionary at every step:
//
//   faceCoupling  inertial;   // default
//   faceCoupling  viscous;
//
// A collocated solver's face flux carries a Rhie-Chow part: the face forces (gravity, the old
// pressure) less the interpolate of the cell forces the predictor saw, times a coefficient.
// inertial: that coefficient is the projection's dt/rho. Where the viscous stress carries the
// weight (a deposit at the viscosity cap) the face forces do not balance, and the flux moves
// the grains by dt/rho times the imbalance, which no viscosity damps: the deposit's surface
// creeps at ten times the speed of its cells (docs/rest.md, "The face coupling").
// viscous: the coefficient is 1/A of the whole momentum matrix, as in interFoam's own
// correction: the same as dt/rho where the flow is inertial (the air, a flowing layer), 1e-5 of
// it in a capped cell, whose flux is then the flux of its velocity. The pressure increment
// keeps the projection's dt/rho.

const Enum<faceCouplingType> faceCouplingNames
({
    { faceCouplingType::inertial, "inertial" },
    { faceCouplingType::viscous, "viscous" },
});

const faceCouplingType faceCoupling
(
    faceCouplingNames.getOrDefault("faceCoupling", pimple.dict(), faceCouplingType::inertial)
);
