/*
** railvib.h -- the public face of the railvib numerical core.
** Vertical vibration of a railway vehicle: the rigid-flexible 7-DOF model
** of Dumitriu & Apostol (2023), as specified in MODEL.md.
*/
#ifndef RAILVIB_H
#define RAILVIB_H

#define RAILVIB_VERSION "1.0.0"

#include "rv_error.h"
#include "rv_params.h"
#include "rv_beam.h"
#include "rv_model.h"
#include "rv_track.h"
#include "rv_comfort.h"
#include "rv_frf.h"
#include "rv_modes.h"
#include "rv_spectrum.h"
#include "rv_grid.h"

#endif
