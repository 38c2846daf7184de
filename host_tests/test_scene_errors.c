/* Scene parser error paths: each bad input gives exit code 2 and exactly the
   message "FILE:LINE: what", and leaves the scene empty. */
#include "check.h"
#include "scene.h"

#include <stdlib.h>
#include <string.h>

/* Lines 1-4 of every case; the case's text starts on line 5. */
#define HEAD "fxr-scene 1\nsize 64 48\n"                                              \
             "camera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n"          \
             "material m ambient 0.1 0.1 0.1 diffuse 0.8 0.8 0.8 specular 0.5 0.5 0.5 shininess 32\n"
#define CAM "camera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n"

static const struct {
    const char *text, *msg;
} cases[] = {
    /* unknown keywords / options */
    {HEAD "lights directional dir 0 0 -1 color 1 1 1\n", "t.scene:5: unknown keyword 'lights'"},
    {HEAD "object cube material m colour 1 0 0\n", "t.scene:5: unknown object option 'colour'"},
    {HEAD "light point pos 0 0 0 color 1 1 1 radius 3\n", "t.scene:5: unknown light option 'radius'"},
    {HEAD "light strobe pos 0 0 0\n", "t.scene:5: bad value 'strobe' for light type (expected directional|point|spot)"},
    {HEAD "cull both\n", "t.scene:5: bad value 'both' for cull (expected off|back|front)"},
    {HEAD "object cube material m shading toon\n", "t.scene:5: bad value 'toon' for shading (expected flat|gouraud|phong)"},
    {HEAD "object cube material m mode wire\n", "t.scene:5: bad value 'wire' for mode (expected fill|line|point)"},
    {HEAD "depth 16 func greater\n", "t.scene:5: bad value 'greater' for depth func (expected less|lequal)"},
    {HEAD "depth 16 less\n", "t.scene:5: depth: expected 'func', got 'less'"},
    /* unsupported options and combinations */
    {HEAD "depth 24\n", "t.scene:5: unsupported depth buffer of 24 bits (only 16, or 'depth off')"},
    {HEAD "light directional dir 0 -1 0 color 1 1 1 attenuation 1 0 0\n", "t.scene:5: 'attenuation' is not an option of a directional light"},
    {HEAD "light point pos 0 0 0 dir 0 0 1 color 1 1 1\n", "t.scene:5: 'dir' is not an option of a point light"},
    {HEAD "object cube material m shading flat normals vertex\n", "t.scene:5: 'normals vertex' is not supported with 'shading flat' (flat shading uses one normal per face: face or newell)"},
    {HEAD "object cube material m translate 1 0 0 rotate 10 0 1 0\n", "t.scene:5: 'rotate' must come before 'translate' (transforms apply in the order written: scale, rotate..., translate)"},
    {HEAD "object cube material m rotate 10 0 1 0 scale 2\n", "t.scene:5: 'scale' must come before 'rotate' and 'translate' (transforms apply in the order written: scale, rotate..., translate)"},
    {HEAD "size 10 10\n", "t.scene:5: 'size' given twice (first at line 2)"},
    {HEAD "object cube material m mode line mode fill\n", "t.scene:5: object option 'mode' given twice (first at line 5)"},
    {HEAD "ambient 0 0 0 \\\n 0.5\n", "t.scene:5: line continuation with '\\' is only allowed for 'object'"},
    {HEAD "object cube material m \\\n", "t.scene:5: '\\' continues past the end of the file"},
    /* missing values */
    {HEAD "clear 1 1\n", "t.scene:5: missing value for clear B"},
    {"fxr-scene 1\nsize 64\n", "t.scene:2: missing value for size H"},
    {HEAD "light spot pos 0 0 0 dir 0 0 -1 color 1 1 1 exponent 2\n", "t.scene:5: spot light: missing 'cutoff DEG'"},
    {HEAD "light point color 1 1 1\n", "t.scene:5: point light: missing 'pos X Y Z'"},
    {HEAD "material k ambient 0 0 0 diffuse 1 1 1 specular 0 0 0\n", "t.scene:5: material: missing 'shininess'"},
    {HEAD "object cube\n", "t.scene:5: object: missing 'material NAME'"},
    {HEAD "object\n", "t.scene:5: missing value for object SHAPE"},
    {HEAD "object sphere 16 material m\n", "t.scene:5: bad integer 'material' for sphere STACKS"},
    {HEAD "object cube material m \\\n  rotate 30 0 1\n", "t.scene:6: missing value for rotate AZ"},
    {"fxr-scene 1\n" CAM, "t.scene:2: no 'size W H' line"},
    {"fxr-scene 1\nsize 8 8\n", "t.scene:2: no 'camera' or 'camera-ortho' line"},
    {"# nothing\n\n", "t.scene:2: empty scene: expected 'fxr-scene 1' as the first line"},
    {"size 8 8\n", "t.scene:1: expected 'fxr-scene 1' as the first line, got 'size'"},
    {"fxr-scene 2\n", "t.scene:1: unsupported scene version 2 (this reader knows 1)"},
    /* bad numbers */
    {HEAD "clear 1 0x1 0\n", "t.scene:5: bad number '0x1' for clear G"},
    {HEAD "clear 1 nan 0\n", "t.scene:5: bad number 'nan' for clear G"},
    {HEAD "clear 1 0.5.5 0\n", "t.scene:5: bad number '0.5.5' for clear G"},
    {HEAD "light directional dir 0 -1 color 1 1 1\n", "t.scene:5: bad number 'color' for light dir Z"},
    {HEAD "ambient 1e999 0 0\n", "t.scene:5: number '1e999' for ambient R is out of range"},
    {"fxr-scene 1\nsize 64.5 48\n", "t.scene:2: bad integer '64.5' for size W"},
    /* unknown material, missing file */
    {HEAD "object cube material gold\n", "t.scene:5: unknown material 'gold' (materials must be defined before use)"},
    {HEAD "object cube material n\nmaterial n ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\n", "t.scene:5: unknown material 'n' (materials must be defined before use)"},
    {HEAD "material m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\n", "t.scene:5: material 'm' already defined at line 4"},
    {HEAD "object no/such/mesh.ply material m\n", "t.scene:5: cannot open 'no/such/mesh.ply': No such file or directory"},
    /* out of range */
    {HEAD "clear 1.5 0 0\n", "t.scene:5: clear R 1.5 is out of range [0, 1]"},
    {HEAD "ambient 0 -0.1 0\n", "t.scene:5: ambient G -0.1 is out of range [0, 1]"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 180 near 1 far 10\n", "t.scene:3: fovy 180 is out of range (0, 180)"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 0 near 1 far 10\n", "t.scene:3: fovy 0 is out of range (0, 180)"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 0 far 10\n", "t.scene:3: near 0 is out of range (0, 1e+06]"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 2 far 2\n", "t.scene:3: far 2 must be greater than near 2"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 5 up 0 1 0 fovy 45 near 1 far 10\n", "t.scene:3: eye and target are the same point"},
    {"fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 0 2 fovy 45 near 1 far 10\n", "t.scene:3: up is parallel to the view direction"},
    {"fxr-scene 1\nsize 8 8\ncamera-ortho eye 0 0 5 target 0 0 0 up 0 1 0 left 1 right -1 bottom -1 top 1 near 1 far 10\n", "t.scene:3: right -1 must be greater than left 1"},
    {HEAD "material k ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 129\n", "t.scene:5: shininess 129 is out of range [0, 128]"},
    {HEAD "material k ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess -1\n", "t.scene:5: shininess -1 is out of range [0, 128]"},
    {HEAD "object sphere 2 8 material m\n", "t.scene:5: sphere SLICES 2 is out of range [3, 1024]"},
    {HEAD "object sphere 8 1 material m\n", "t.scene:5: sphere STACKS 1 is out of range [2, 1024]"},
    {HEAD "object grid 0 4 material m\n", "t.scene:5: grid NX 0 is out of range [1, 1024]"},
    {HEAD "light spot pos 0 0 0 dir 0 0 -1 cutoff 95 exponent 2 color 1 1 1\n", "t.scene:5: spot cutoff 95 is out of range (0, 90]"},
    {HEAD "light spot pos 0 0 0 dir 0 0 -1 cutoff 45 exponent 200 color 1 1 1\n", "t.scene:5: spot exponent 200 is out of range [0, 128]"},
    {HEAD "light point pos 0 0 0 color 1 1 1 attenuation 0 0 0\n", "t.scene:5: attenuation 0 0 0 divides by zero"},
    {HEAD "light point pos 0 0 0 color 1 1 1 attenuation 1 -1 0\n", "t.scene:5: attenuation KL -1 is out of range [0, 1e+06]"},
    {HEAD "light directional dir 0 0 0 color 1 1 1\n", "t.scene:5: light dir is the zero vector"},
    {HEAD "object cube material m scale 0\n", "t.scene:5: scale 0 makes the object flat (must be non-zero)"},
    {HEAD "object cube material m rotate 10 0 0 0\n", "t.scene:5: rotate axis is the zero vector"},
    {HEAD "object cube material m translate 1 2 3e7\n", "t.scene:5: translate Z 3e+07 is out of range [-1e+06, 1e+06]"},
    {HEAD "object cube material m offset 1\n", "t.scene:5: missing value for offset UNITS"},
    {HEAD "cull back front\n", "t.scene:5: unexpected 'front' after cull off|back|front"},
    /* colors material|vertex */
    {HEAD "object cube material m colors rgb\n", "t.scene:5: bad value 'rgb' for colors (expected material|vertex)"},
    {HEAD "object cube material m colors vertex colors material\n", "t.scene:5: object option 'colors' given twice (first at line 5)"},
    {HEAD "object cube material m colors vertex\n", "t.scene:5: 'colors vertex' needs per-vertex colours, but the built-in cube has none"},
    {HEAD "object host_tests/data/ply/teapot.ply material m \\\n  colors vertex\n",
     "t.scene:6: 'colors vertex' needs per-vertex colours, but 'host_tests/data/ply/teapot.ply' has none (no red green blue vertex properties)"},
};

FXR_TEST(scene_error_messages)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    char err[1024];
    if (!s)
        return;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char name[64];
        snprintf(name, sizeof name, "error case %zu", i);
        memset(err, 'x', sizeof err);
        err[sizeof err - 1] = '\0';
        int r = fxr_host_scene_parse(s, cases[i].text, strlen(cases[i].text), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT(name, r, 2);
        FXR_CHECK(name, strcmp(err, cases[i].msg) == 0);
        if (strcmp(err, cases[i].msg) != 0)
            printf("  case %zu\n    got  %s\n    want %s\n", i, err, cases[i].msg);
        FXR_CHECK_EQ_INT(name, s->nobjects, 0);
    }
    free(s);
}

FXR_TEST(scene_error_limits)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    char *t = malloc(200000);
    char err[1024];
    if (!s || !t) {
        free(s);
        free(t);
        return;
    }
    int r;
    char want[256];
    /* size W H: 1..FXR_MAX_FB_DIM, the core's largest frame (fxr/raster.h) */
    snprintf(t, 200000, "fxr-scene 1\nsize %d %d\n" CAM, (int)FXR_MAX_FB_DIM, (int)FXR_MAX_FB_DIM);
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("size FXR_MAX_FB_DIM x FXR_MAX_FB_DIM", r, 0);
    fxr_host_scene_free(s);
    snprintf(t, 200000, "fxr-scene 1\nsize %d 8\n", (int)FXR_MAX_FB_DIM + 1);
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    snprintf(want, sizeof want, "t.scene:2: size W %d is out of range [1, %d]", (int)FXR_MAX_FB_DIM + 1, (int)FXR_MAX_FB_DIM);
    FXR_CHECK_EQ_INT("size W FXR_MAX_FB_DIM + 1", r, 2);
    FXR_CHECK("size W message", strcmp(err, want) == 0);
    snprintf(t, 200000, "fxr-scene 1\nsize 8 %d\n", (int)FXR_MAX_FB_DIM + 1);
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    snprintf(want, sizeof want, "t.scene:2: size H %d is out of range [1, %d]", (int)FXR_MAX_FB_DIM + 1, (int)FXR_MAX_FB_DIM);
    FXR_CHECK_EQ_INT("size H FXR_MAX_FB_DIM + 1", r, 2);
    FXR_CHECK("size H message", strcmp(err, want) == 0);
    FXR_CHECK("size 0 message", fxr_host_scene_parse(s, "fxr-scene 1\nsize 0 48\n", 22, "t.scene", err, sizeof err) == 2 &&
              strncmp(err, "t.scene:2: size W 0 is out of range [1, ", 40) == 0);
    /* lights: FXR_MAX_LIGHTS accepted, one more refused at its line */
    strcpy(t, HEAD);
    for (int i = 0; i < FXR_MAX_LIGHTS; i++)
        strcat(t, "light point pos 0 0 0 color 1 1 1\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("FXR_MAX_LIGHTS lights", r, 0);
    FXR_CHECK_EQ_INT("FXR_MAX_LIGHTS lights parsed", s->nlights, FXR_MAX_LIGHTS);
    fxr_host_scene_free(s);
    strcat(t, "light point pos 0 0 0 color 1 1 1\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    snprintf(want, sizeof want, "t.scene:%d: too many lights (at most %d: the core's FXR_MAX_LIGHTS)", 5 + FXR_MAX_LIGHTS, FXR_MAX_LIGHTS);
    FXR_CHECK_EQ_INT("FXR_MAX_LIGHTS + 1 lights", r, 2);
    FXR_CHECK("FXR_MAX_LIGHTS + 1 lights message", strcmp(err, want) == 0);
    if (strcmp(err, want) != 0)
        printf("  got  %s\n  want %s\n", err, want);
    /* 257 objects */
    strcpy(t, HEAD);
    for (int i = 0; i < 257; i++)
        strcat(t, "object quad material m\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("257 objects", r, 2);
    FXR_CHECK("257 objects message", strcmp(err, "t.scene:261: too many objects (at most 256)") == 0);
    /* the 4 Mi-vertex scene budget, at its value and one past it: with
       16-bit indices 64 grids of 255 x 257 = 65,535 vertices and 16 quads
       are exactly 4,194,304 vertices, one more quad is refused at its line;
       with 32-bit indices five 1025 x 1025 spheres (the 4th crosses it) */
    if (FXR_INDEX_BITS == 16) {
        strcpy(t, HEAD);
        for (int i = 0; i < 64; i++)
            strcat(t, "object grid 254 256 material m\n");
        for (int i = 0; i < 16; i++)
            strcat(t, "object quad material m\n");
        r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT("vertex budget: exactly 4194304 vertices", r, 0);
        if (r)
            printf("  %s\n", err);
        fxr_host_scene_free(s);
        strcat(t, "object quad material m\n");
        r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT("vertex budget: one quad more", r, 2);
        FXR_CHECK("vertex budget message", strcmp(err, "t.scene:85: scene too large: more than 4194304 vertices in all meshes") == 0);
        if (strcmp(err, "t.scene:85: scene too large: more than 4194304 vertices in all meshes") != 0)
            printf("  got  %s\n", err);
        FXR_CHECK_EQ_INT("vertex budget frees", s->nobjects, 0);
    } else {
        strcpy(t, HEAD);
        for (int i = 0; i < 5; i++)
            strcat(t, "object sphere 1024 1024 material m\n");
        r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT("vertex budget", r, 2);
        FXR_CHECK("vertex budget message", strcmp(err, "t.scene:8: scene too large: more than 4194304 vertices in all meshes") == 0);
        FXR_CHECK_EQ_INT("vertex budget frees", s->nobjects, 0);
    }
    /* 64 materials, 16 rotates per object, 256 tokens per line, 256 objects:
       each at its value, then one past it */
    strcpy(t, "fxr-scene 1\nsize 8 8\n" CAM);
    for (int i = 0; i < 64; i++)
        sprintf(t + strlen(t), "material m%d ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\n", i);
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("64 materials", r, 0);
    fxr_host_scene_free(s);
    strcat(t, "material m64 ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("65 materials", r, 2);
    FXR_CHECK("65 materials message", strcmp(err, "t.scene:68: too many materials (at most 64)") == 0);
    strcpy(t, HEAD "object cube material m");
    for (int i = 0; i < 16; i++)
        strcat(t, " rotate 10 0 1 0");
    strcat(t, "\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("16 rotates", r, 0);
    fxr_host_scene_free(s);
    strcpy(t + strlen(t) - 1, " rotate 10 0 1 0\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("17 rotates", r, 2);
    FXR_CHECK("17 rotates message", strcmp(err, "t.scene:5: too many rotates (at most 16)") == 0);
    /* 256 tokens on one (continued) line: "object cube material m" and 84
       times "offset 0 0" */
    strcpy(t, HEAD "object cube material m");
    for (int i = 0; i < 84; i++)
        strcat(t, " \\\n offset 0 0");   /* 3 tokens each, continued lines */
    strcat(t, "\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    /* 4 + 84 * 3 = 256 tokens: the tokenizer takes them (the parser then
       refuses the repeated 'offset', which shows the line was read) */
    FXR_CHECK("256 tokens are read", r == 2 && strstr(err, "object option 'offset' given twice") != NULL);
    strcpy(t + strlen(t) - 1, " x\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK("257 tokens refused", r == 2 && strstr(err, "too many values on one line (at most 256)") != NULL);
    if (!(r == 2 && strstr(err, "too many values on one line (at most 256)") != NULL))
        printf("  got  %s\n", err);
    strcpy(t, HEAD);
    for (int i = 0; i < 256; i++)
        strcat(t, "object quad material m\n");
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("256 objects", r, 0);
    fxr_host_scene_free(s);
    /* a line of 65535 bytes is read, one of 65536 is not */
    strcpy(t, HEAD "clear 0 0 0");
    {
        size_t n0 = strlen(t), body = n0 - strlen(HEAD);
        memset(t + n0, ' ', 65535 - body);
        t[strlen(HEAD) + 65535] = '\0';
        r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT("65535-byte line", r, 0);
        fxr_host_scene_free(s);
        strcat(t, " ");
        r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT("65536-byte line", r, 2);
        FXR_CHECK("65536-byte line message", strcmp(err, "t.scene:5: line longer than 65536 bytes") == 0);
    }
    /* a line longer than 64 KiB */
    strcpy(t, HEAD "clear 0 0 0 ");
    size_t n = strlen(t);
    memset(t + n, ' ', 70000);
    t[n + 70000] = '\0';
    r = fxr_host_scene_parse(s, t, strlen(t), "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("long line", r, 2);
    FXR_CHECK("long line message", strcmp(err, "t.scene:5: line longer than 65536 bytes") == 0);
    /* NUL byte */
    static const char nul[] = "fxr-scene 1\nsize 8\0 8\n";
    r = fxr_host_scene_parse(s, nul, sizeof nul - 1, "t.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("NUL byte", r, 2);
    FXR_CHECK("NUL message", strcmp(err, "t.scene:2: NUL byte in the scene text") == 0);
    /* a tiny error buffer is truncated, not overrun */
    char small[8];
    r = fxr_host_scene_parse(s, "bogus\n", 6, "t.scene", small, sizeof small);
    FXR_CHECK_EQ_INT("small err buffer", r, 2);
    FXR_CHECK("small err buffer truncated", strcmp(small, "t.scene") == 0);
    /* missing scene file */
    r = fxr_host_scene_load(s, "host_tests/data/scenes/no-such.scene", err, sizeof err);
    FXR_CHECK_EQ_INT("missing scene file", r, 2);
    FXR_CHECK("missing scene message", strcmp(err, "host_tests/data/scenes/no-such.scene:0: cannot open: No such file or directory") == 0);
    free(t);
    free(s);
}
