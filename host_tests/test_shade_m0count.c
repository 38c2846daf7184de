/* `make shade-m0-count`: guest instructions of fxr_shade (and of
   fxr_pow_table_build) on a Cortex-M0 under QEMU (microbit), counted by the
   firmware port's instruction-count plugin between fxr_fw_mark_begin and
   fxr_fw_mark_end.  Built by host_tests/shade.mk once per SHADE_M0_CASE
   with the firmware port's startup code; in the fxr-tests build (no
   SHADE_M0_COUNT) this file is empty.
   Cases: 0 no light; 1 directional Blinn; 2 directional Phong; 3 point
   Blinn; 4 spot Blinn (exponent 10); 5 four directional Blinn; 6 one
   directional, no specular; 7 four builds of a 128 table; 8 one build of a
   127.5 table (fractional exponent). */
#ifdef SHADE_M0_COUNT
#include "fw.h"
#include "fxr/shade.h"
static uint32_t begins, ends;
__attribute__((noinline, noipa)) void fxr_fw_mark_begin(void) { begins++; }
__attribute__((noinline, noipa)) void fxr_fw_mark_end(void) { ends++; }
void fxr_fw_puts(const char *s) { uint32_t n = 0; while (s[n]) n++; fxr_fw_write(s, n); }
int fxr_fw_report(void) { return 0; }
static fxr_pow_table shine, spot;
static fxr_lighting L;
static fxr_material m;
volatile int32_t sink;
#define N 64   /* shaded points per run: one counted region each */
int fxr_fw_main(void)
{
    fxr_pow_table_build(&shine, FXR_Q16_INT(32));
    fxr_pow_table_build(&spot, FXR_Q16_INT(10));
    m.ambient.r = m.ambient.g = m.ambient.b = 3000;
    m.diffuse.r = 9000; m.diffuse.g = 8000; m.diffuse.b = 7000;
    m.specular.r = m.specular.g = m.specular.b = SHADE_M0_CASE == 6 ? 0 : 8000;
    m.shininess = &shine; m.model = SHADE_M0_CASE == 2 ? FXR_MODEL_PHONG : FXR_MODEL_BLINN;
    L.global_ambient.r = L.global_ambient.g = L.global_ambient.b = 3277;
    L.nlights = SHADE_M0_CASE == 0 ? 0 : SHADE_M0_CASE == 5 ? 4 : 1;
    for (int i = 0; i < 4; i++) {
        fxr_light *l = &L.light[i];
        l->type = SHADE_M0_CASE == 3 ? FXR_LIGHT_POINT : SHADE_M0_CASE == 4 ? FXR_LIGHT_SPOT : FXR_LIGHT_DIRECTIONAL;
        l->to_light.x = 6000 + 1000 * i; l->to_light.y = 9000; l->to_light.z = 11000;   /* ~unit */
        l->position.x = FXR_Q16_INT(3); l->position.y = FXR_Q16_INT(4 + i); l->position.z = FXR_Q16_INT(-2);
        l->spot_dir.x = -5000; l->spot_dir.y = -12000; l->spot_dir.z = -10000;
        l->spot_cos_cutoff = 4000; l->spot_exp = &spot;
        l->color.r = l->color.g = l->color.b = 16384;
        l->ambient.r = 1000; l->kc = FXR_Q16_ONE; l->kl = FXR_Q16_ONE / 10; l->kq = FXR_Q16_ONE / 100;
    }
#if SHADE_M0_CASE == 7
    fxr_fw_mark_begin();
    for (int k = 0; k < 4; k++) fxr_pow_table_build(&shine, FXR_Q16_INT(128));
    fxr_fw_mark_end();
#elif SHADE_M0_CASE == 8
    fxr_fw_mark_begin();
    fxr_pow_table_build(&shine, FXR_Q16_INT(127) + 0x8000);
    fxr_fw_mark_end();
#else
    fxr_rgb14 o;
    for (int i = 0; i < N; i++) {
        fxr_vec3 p = { FXR_Q16_INT(1) + i * 3000, -FXR_Q16_INT(2) + i * 1000, -FXR_Q16_INT(8) };
        fxr_vec3q14 n = { 2000 + 40 * i, 3000 - 20 * i, 15900 - 10 * i };
        fxr_fw_mark_begin();
        fxr_shade(&L, &m, &p, &n, &o);
        fxr_fw_mark_end();
        sink = o.r + o.g + o.b;
    }
#endif
    fxr_fw_puts("done\n");
    return 0;
}
#else
typedef int fxr_shade_m0count_empty;   /* ISO C wants a declaration */
#endif
