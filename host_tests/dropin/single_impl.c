/* The one file of the program that holds fxr's definitions (stb style). */
#define FXR_IMPLEMENTATION
#include "fxr_single.h"
