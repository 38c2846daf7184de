/* The symbol of the core's configuration (fxr/config_id.h), for the
   references of every unit to resolve to: one byte. */
#include "fxr/config_id.h"

const char FXR_CONFIG_SYM = 1;
