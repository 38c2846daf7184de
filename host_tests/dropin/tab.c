/* The example table of the consumer image (ports/fw/example.h): one baked
 * scene.  It also proves that fxr::fxr carried the core's configuration to
 * this target: with FXR_CONFIG_FILE set on the library, every user must see
 * the same definition (INTERFACE_COMPILE_DEFINITIONS), or its structs and
 * options could silently differ from the core's. */
#include "example.h"

#if defined(FW_EXPECT_CONFIG) && !defined(FXR_CONFIG_FILE)
#error "fxr::fxr was built with FXR_CONFIG_FILE but did not pass it to its users"
#endif
#ifndef FXR_FW_EXAMPLE
#error "build with -DFXR_FW_EXAMPLE=fxr_example_NAME"
#endif

extern const fxr_example FXR_FW_EXAMPLE;
const fxr_example *const fxr_fw_examples[] = { &FXR_FW_EXAMPLE, 0 };
