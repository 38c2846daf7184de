/* Seed tables for fixed.c (generated data in fixed_tables.c). */
#ifndef FXR_FIXED_TABLES_H
#define FXR_FIXED_TABLES_H
#include <stdint.h>
extern const uint16_t fxr_sin_tab[256];
extern const uint32_t fxr_rsqrt_seed[96];
extern const uint32_t fxr_recip_seed[64];
#endif
