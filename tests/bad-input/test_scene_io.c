/* Unit test of the scene loader: values, overrides, line numbers, robustness. */
/* usage: test_scene_io GOOD_SCENE [CASE.json...]; each case must fail with the line in its
   .expected file, so run it from the source root (the paths in the messages are relative). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/scene_io.h"
#include "test_macros.h"

#define ERR_MAX 1024

static const char full_scene[] =
    "{\n"
    "  \"name\": \"full\",\n"
    "  \"description\": \"every key of the format\",\n"
    "  \"beam\": {\n"
    "    \"geometry\": { \"type\": \"arc\", \"center\": [1, 2], \"radius\": 3,\n"
    "                  \"start_angle\": -90, \"sweep\": 180 },\n"
    "    \"elements\": 8,\n"
    "    \"formulation\": \"berzeri-shabana\",\n"
    "    \"strain\": { \"bending\": \"material\" },\n"
    "    \"section\": { \"EA\": 1e8, \"EI\": 2e5, \"rhoA\": 7.5 },\n"
    "    \"quadrature\": { \"axial\": 4, \"bending\": 2 }\n"
    "  },\n"
    "  \"supports\": [\n"
    "    { \"at\": \"start\", \"type\": \"clamped\", \"slope\": \"vector\" },\n"
    "    { \"at\": \"end\", \"type\": \"pinned\" },\n"
    "    { \"at\": { \"node\": 3 }, \"type\": \"fix\", \"fix\": [\"slope_y\", \"x\"] },\n"
    "    { \"at\": { \"s\": 1.5 }, \"fix\": [\"y\"] }\n"
    "  ],\n"
    "  \"loads\": [\n"
    "    { \"type\": \"force\", \"at\": \"middle\", \"value\": [10, -20] },\n"
    "    { \"type\": \"torque\", \"at\": { \"node\": 8 }, \"value\": -3.5 },\n"
    "    { \"type\": \"gravity\", \"value\": [0, -9.81] }\n"
    "  ],\n"
    "  \"study\": { \"type\": \"static\", \"load_steps\": 7, \"tolerance\": 1e-8,\n"
    "             \"max_iterations\": 40, \"linear_solver\": \"dense\" }\n"
    "}\n";

static ancf_status load(const char *text, const char *const *ov, int n, ancf_scene_def *d,
                        char *err)
{
    return ancf_scene_load_string(text, "t.json", ov, n, d, err, ERR_MAX);
}

/* Loads text and checks that it fails with exactly the message want. */
static void expect_error(const char *text, const char *const *ov, int n, const char *want)
{
    ancf_scene_def d;
    char err[ERR_MAX];
    ancf_status st = load(text, ov, n, &d, err);
    ENSURE(st == ANCF_ERR_INVALID);
    if (strcmp(err, want) != 0) {
        fprintf(stderr, "message mismatch\n  want: %s\n  got:  %s\n", want, err);
        test_failures++;
    }
}

static void test_full_scene(void)
{
    ancf_scene_def d;
    char err[ERR_MAX];
    const double pi = 3.14159265358979323846;
    ENSURE(load(full_scene, NULL, 0, &d, err) == ANCF_OK);
    if (err[0]) fprintf(stderr, "unexpected error: %s\n", err);
    ENSURE(strcmp(d.name, "full") == 0);
    ENSURE(strcmp(d.description, "every key of the format") == 0);
    ENSURE(d.geometry.type == ANCF_GEOM_ARC);
    ENSURE(d.geometry.center[0] == 1 && d.geometry.center[1] == 2);
    ENSURE(d.geometry.radius == 3);
    ENSURE(d.geometry.start_angle_deg == -90 && d.geometry.sweep_deg == 180);
    ENSURE(d.elements == 8);
    ENSURE(d.formulation.energy == ANCF_ENERGY_DECOUPLED);
    ENSURE(d.formulation.axial == ANCF_AXIAL_GREEN);        /* from berzeri-shabana */
    ENSURE(d.formulation.bending == ANCF_BENDING_MATERIAL); /* beam.strain override */
    ENSURE(d.formulation.quad_axial == 4 && d.formulation.quad_bending == 2);
    ENSURE(!d.section.geometric);
    ENSURE(d.section.EA == 1e8 && d.section.EI == 2e5 && d.section.rhoA == 7.5);
    ENSURE(d.section.EI4 == 0);

    ENSURE(d.n_supports == 4);
    ENSURE(d.supports[0].type == ANCF_SUPPORT_CLAMPED && d.supports[0].slope_vector == 1);
    ENSURE(d.supports[0].at.kind == ANCF_AT_START);
    ENSURE(d.supports[1].type == ANCF_SUPPORT_PINNED && d.supports[1].at.kind == ANCF_AT_END);
    ENSURE(d.supports[1].at.node == 8);
    ENSURE_CLOSE(d.supports[1].at.s, 3 * pi, 1e-12);
    ENSURE(d.supports[2].type == ANCF_SUPPORT_FIX);
    ENSURE(d.supports[2].at.kind == ANCF_AT_NODE && d.supports[2].at.node == 3);
    ENSURE(d.supports[2].fix_mask == (ANCF_FIX_X | ANCF_FIX_SLOPE_Y));
    ENSURE(d.supports[3].type == ANCF_SUPPORT_FIX && d.supports[3].fix_mask == ANCF_FIX_Y);
    ENSURE(d.supports[3].at.kind == ANCF_AT_S && d.supports[3].at.s == 1.5);

    ENSURE(d.n_loads == 3);
    ENSURE(d.loads[0].type == ANCF_LOAD_FORCE && d.loads[0].at.kind == ANCF_AT_MIDDLE);
    ENSURE_CLOSE(d.loads[0].at.s, 1.5 * pi, 1e-12);
    ENSURE(d.loads[0].value[0] == 10 && d.loads[0].value[1] == -20);
    ENSURE(d.loads[1].type == ANCF_LOAD_TORQUE && d.loads[1].value[0] == -3.5);
    ENSURE(d.loads[1].at.kind == ANCF_AT_NODE && d.loads[1].at.node == 8);
    ENSURE(d.loads[2].type == ANCF_LOAD_GRAVITY);
    ENSURE(d.loads[2].value[0] == 0 && d.loads[2].value[1] == -9.81);

    ENSURE(d.study.type == ANCF_STUDY_STATIC);
    ENSURE(d.study.load_steps == 7 && d.study.tolerance == 1e-8);
    ENSURE(d.study.max_iterations == 40);
    ENSURE(strcmp(d.study.linear_solver, "dense") == 0);
}

static void test_defaults_and_derived(void)
{
    static const char text[] =
        "{\"beam\": {\"geometry\": {\"type\": \"line\", \"start\": [0, 0], \"end\": [2, 0]},\n"
        " \"elements\": 16, \"section\": {\"E\": 2.07e11, \"width\": 0.1, \"height\": 0.1,"
        " \"density\": 7850}}}";
    ancf_scene_def d;
    char err[ERR_MAX];
    ENSURE(load(text, NULL, 0, &d, err) == ANCF_OK);
    ENSURE(d.name[0] == '\0');
    ENSURE(d.formulation.energy == ANCF_ENERGY_DECOUPLED);
    ENSURE(d.formulation.axial == ANCF_AXIAL_BIOT);
    ENSURE(d.formulation.bending == ANCF_BENDING_MATERIAL);
    ENSURE(d.formulation.quad_axial == 5 && d.formulation.quad_bending == 3);
    ENSURE(d.section.geometric == 1);
    ENSURE_CLOSE(d.section.EA, 2.07e9, 1e-6);
    ENSURE_CLOSE(d.section.EI, 1.725e6, 1e-9);
    ENSURE_CLOSE(d.section.EI4, 2.07e11 * 0.1 * 1e-5 / 80, 1e-12);
    ENSURE_CLOSE(d.section.rhoA, 78.5, 1e-12);
    ENSURE(d.n_supports == 0 && d.n_loads == 0);
    ENSURE(d.study.type == ANCF_STUDY_STATIC && d.study.load_steps == 10);
    ENSURE(d.study.tolerance == 1e-10 && d.study.max_iterations == 25);
    ENSURE(strcmp(d.study.linear_solver, "default") == 0);
}

static void test_presets_and_circle(void)
{
    static const char text[] =
        "{\"beam\": {\"geometry\": {\"type\": \"circle\", \"center\": [0, 0], \"radius\": 2},\n"
        " \"elements\": 12, \"formulation\": \"st-venant-kirchhoff\",\n"
        " \"section\": {\"E\": 1e7, \"width\": 0.5, \"height\": 0.2}},\n"
        " \"supports\": [{\"at\": \"end\", \"type\": \"pinned\"}],\n"
        " \"loads\": [{\"type\": \"force\", \"at\": {\"s\": 12.566370614359172},"
        " \"value\": [1, 0]},\n"
        "           {\"type\": \"force\", \"at\": {\"node\": 11}, \"value\": [0, 1]}],\n"
        " \"study\": {\"load_steps\": 3}}";
    const char *const ov_node[] = {"loads[1].at.node=12"};
    ancf_scene_def d;
    char err[ERR_MAX];
    ENSURE(load(text, NULL, 0, &d, err) == ANCF_OK);
    ENSURE(d.geometry.type == ANCF_GEOM_CIRCLE && d.geometry.radius == 2);
    ENSURE(d.formulation.energy == ANCF_ENERGY_SVK);
    ENSURE(d.formulation.axial == ANCF_AXIAL_GREEN);
    ENSURE(d.formulation.bending == ANCF_BENDING_MATERIAL);
    ENSURE(d.supports[0].at.kind == ANCF_AT_NODE && d.supports[0].at.node == 0);
    ENSURE(d.loads[0].at.kind == ANCF_AT_S);
    ENSURE(d.loads[1].at.node == 11);
    ENSURE(d.study.type == ANCF_STUDY_STATIC && d.study.load_steps == 3); /* type defaults */
    /* a ring of 12 elements has 12 nodes */
    expect_error(text, ov_node, 1,
                 "--set loads[1].at.node: expected a node index from 0 to 11 (the beam has 12 "
                 "nodes), got 12");
    {
        static const char *const preset[] = {"beam.formulation=berzeri-shabana"};
        ENSURE(load(text, preset, 1, &d, err) == ANCF_OK);
        ENSURE(d.formulation.energy == ANCF_ENERGY_DECOUPLED);
        ENSURE(d.formulation.axial == ANCF_AXIAL_GREEN);
        ENSURE(d.formulation.bending == ANCF_BENDING_GEOMETRIC);
    }
}

static void test_overrides(const char *good)
{
    const char *const ov[] = {
        "beam.elements=64",
        "beam.formulation=berzeri-shabana", /* not JSON: taken as a string */
        "loads[0].value=[1.5, -2]",
        "loads[1]={\"type\": \"torque\", \"at\": {\"node\": 32}, \"value\": 5}", /* appends */
        "study.linear_solver=\"klu\"",
        "name=my scene",
        "beam.section={\"EA\": 3e9, \"EI\": 4e6}",
        "beam.elements=32", /* later wins */
    };
    ancf_scene_def d;
    char err[ERR_MAX];
    ancf_status st = ancf_scene_load_file(good, ov, (int)(sizeof ov / sizeof ov[0]), &d, err,
                                          sizeof err);
    ENSURE(st == ANCF_OK);
    if (st != ANCF_OK) fprintf(stderr, "error: %s\n", err);
    ENSURE(d.elements == 32);
    ENSURE(d.formulation.axial == ANCF_AXIAL_GREEN);
    ENSURE(d.formulation.bending == ANCF_BENDING_GEOMETRIC);
    ENSURE(d.n_loads == 2);
    ENSURE(d.loads[0].value[0] == 1.5 && d.loads[0].value[1] == -2);
    ENSURE(d.loads[1].type == ANCF_LOAD_TORQUE && d.loads[1].at.node == 32);
    ENSURE(strcmp(d.study.linear_solver, "klu") == 0);
    ENSURE(strcmp(d.name, "my scene") == 0);
    ENSURE(!d.section.geometric && d.section.EA == 3e9 && d.section.EI == 4e6);

    {
        const char *const o1[] = {"study={\"type\": \"static\", \"load_steps\": 0}"};
        const char *const o2[] = {"beam.geometry.type=circle"};
        const char *const o3[] = {"supports[1].at=start"};
        const char *const o4[] = {"beam.quadrature"};
        const char *const o5[] = {"loads[0].value[2]=1"};
        const char *const o6[] = {"beam.section={\"E\": [1,}"};
        ancf_scene_def e;
        ENSURE(ancf_scene_load_file(good, o1, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        ENSURE(strcmp(err, "--set study.load_steps: expected an integer >= 1, got 0") == 0);
        /* the override is fine, the file's line geometry keys are not */
        ENSURE(ancf_scene_load_file(good, o2, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        ENSURE(strstr(err, "good.json:5: beam.geometry.start: unknown key 'start' for a 'circle' "
                           "geometry") != NULL);
        /* appending an element creates it; it then misses its type */
        ENSURE(ancf_scene_load_file(good, o3, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        ENSURE(strcmp(err, "--set supports[1]: missing required key 'type'") == 0);
        ENSURE(ancf_scene_load_file(good, o4, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        ENSURE(strcmp(err, "--set beam.quadrature: malformed override (expected json.path=value)") == 0);
        ENSURE(ancf_scene_load_file(good, o5, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        /* the error is at loads[0].value, which the file gives: reported at its line */
        ENSURE(strstr(err, "good.json:12: loads[0].value: expected an array of 2 numbers [Fx, Fy], "
                           "got an array of 3 elements") != NULL);
        ENSURE(ancf_scene_load_file(good, o6, 1, &e, err, sizeof err) == ANCF_ERR_INVALID);
        ENSURE(strncmp(err, "--set beam.section: invalid JSON value near", 43) == 0);
    }
}

static void test_lines(void)
{
    /* values on their own lines, CRLF endings, an escaped key */
    static const char crlf[] =
        "{\r\n  \"beam\":\r\n  {\r\n    \"geometry\": {\"type\": \"line\", \"start\": [0, 0],\r\n"
        "      \"end\": [\r\n        2,\r\n        \"x\"\r\n      ]}\r\n  }\r\n}\r\n";
    static const char escaped[] =
        "{\"be\\u0061m\": {\n\"geometry\": {\"type\": \"line\", \"start\": [0, 0], \"end\": [1, 0]},\n"
        "\"elements\":\n\n-3}}";
    static const char value_below_key[] =
        "{\n\"beam\": {\n\"geometry\": {\"type\": \"line\", \"start\": [0, 0], \"end\": [1, 0]},\n"
        "\"elements\": 2, \"section\":\n  {\"E\": 1, \"width\": 1, \"height\": 1, \"EA\": 1}}}";
    static const char weird_key[] =
        "{\n\n\"a\\nb\\u0000c\": 1}";
    static const char unknown_deep[] =
        "{\"beam\": {\"geometry\": {\"type\": \"line\", \"start\": [0, 0], \"end\": [1, 0]},\n"
        "\"elements\": 2, \"section\": {\"EA\": 1, \"EI\": 1}},\n"
        "\"supports\": [{\"at\": \"start\", \"type\": \"clamped\"},\n"
        "  {\"at\": \"end\",\n   \"type\": \"pinned\", \"slope\": \"vector\"}]}";
    expect_error(crlf, NULL, 0, "t.json:7: beam.geometry.end[1]: expected a number, got the string \"x\"");
    expect_error(escaped, NULL, 0, "t.json:5: beam.elements: expected an integer >= 1, got -3");
    expect_error(value_below_key, NULL, 0,
                 "t.json:5: beam.section.EA: cannot be combined with 'E': give either E, width, "
                 "height [, density] or EA, EI [, rhoA]");
    expect_error(weird_key, NULL, 0,
                 "t.json:3: a?b: unknown key 'a?b' (known keys: name, description, beam, supports, "
                 "loads, study, accuracy)");
    expect_error(unknown_deep, NULL, 0,
                 "t.json:5: supports[1].slope: unknown key 'slope' for a 'pinned' support (known "
                 "keys: at, type)");
    expect_error("{\n\"beam\": 1,\n\"beam\": 2}", NULL, 0, "t.json:3: beam: duplicate key 'beam'");
    expect_error("\n\n{\"name\": \"x\" \"beam\": 1}", NULL, 0, "t.json:3: syntax error near '\"beam\": 1}'");
    expect_error("{\"name\": \"x\",\n\"beam\": {\n", NULL, 0, "t.json:2: syntax error: unexpected end of file");
    expect_error("   \n  ", NULL, 0, "t.json:1: syntax error: the file is empty");
    expect_error("\xEF\xBB\xBF{\"beam\": 1}", NULL, 0, "t.json:1: beam: expected an object, got 1");
}

/* Every truncation and many single-byte edits of a valid scene: never crash, and every
   failure is one non-empty line. */
static void test_robustness(void)
{
    static const char subst[] = {'"', '{', '}', '[', ']', ',', ':', '0', '-', 'e', 'x', '\\',
                                 ' ', '\n', (char)0x80, (char)0xff, 1};
    size_t len = strlen(full_scene), i, k;
    char *buf = malloc(len + 1);
    char err[ERR_MAX];
    ancf_scene_def d;
    int bad_lines = 0;
    if (!buf) {
        ENSURE(buf != NULL);
        return;
    }
    for (i = 0; i <= len; i++) {
        memcpy(buf, full_scene, i);
        buf[i] = '\0';
        if (load(buf, NULL, 0, &d, err) != ANCF_OK && (!err[0] || strchr(err, '\n'))) bad_lines++;
    }
    for (i = 0; i < len; i++) {
        for (k = 0; k < sizeof subst; k++) {
            memcpy(buf, full_scene, len + 1);
            buf[i] = subst[k];
            if (load(buf, NULL, 0, &d, err) != ANCF_OK && (!err[0] || strchr(err, '\n')))
                bad_lines++;
        }
    }
    ENSURE(bad_lines == 0);
    free(buf);
}

static void test_limits(void)
{
    char *deep = malloc(5000);
    char err[ERR_MAX], small[8];
    ancf_scene_def d;
    int i;
    if (!deep) return;
    /* deeper than cJSON's own limit and deeper than ours */
    strcpy(deep, "{\"name\":\n");
    for (i = 0; i < 2000; i++) strcat(deep, "[");
    expect_error(deep, NULL, 0, "t.json:2: nesting deeper than 64 levels");
    strcpy(deep, "{\"name\":\n");
    for (i = 0; i < 100; i++) strcat(deep, "[");
    for (i = 0; i < 100; i++) strcat(deep, "]");
    strcat(deep, "}");
    expect_error(deep, NULL, 0, "t.json:2: nesting deeper than 64 levels");
    {
        char ov[400] = "description=";
        const char *const o[] = {ov};
        for (i = 0; i < 80; i++) strcat(ov, "[");
        for (i = 0; i < 80; i++) strcat(ov, "]");
        expect_error("{}", o, 1, "--set description: nesting deeper than 64 levels");
    }
    free(deep);

    expect_error("{\"beam\": 1e400}", NULL, 0, "t.json:1: beam: expected an object, got 1e400");
    expect_error("{\"beam\": {\"geometry\": {\"type\": \"line\", \"start\": [0, 0], "
                 "\"end\": [1, 0]}, \"elements\": 1e400}}",
                 NULL, 0, "t.json:1: beam.elements: too large: 1e400 (the limit is 1000000)");

    /* tiny and missing error buffers */
    ENSURE(ancf_scene_load_string("{", "t.json", NULL, 0, &d, small, sizeof small) == ANCF_ERR_INVALID);
    ENSURE(strlen(small) == sizeof small - 1);
    ENSURE(ancf_scene_load_string("{", "t.json", NULL, 0, &d, NULL, 0) == ANCF_ERR_INVALID);
    ENSURE(ancf_scene_load_string(NULL, NULL, NULL, 0, &d, err, sizeof err) == ANCF_ERR_INVALID);

    /* too many supports */
    {
        char *many = malloc(8192);
        if (many) {
            strcpy(many, "{\"beam\": {\"geometry\": {\"type\": \"line\", \"start\": [0, 0], "
                         "\"end\": [1, 0]}, \"elements\": 2, \"section\": {\"EA\": 1, \"EI\": 1}},\n"
                         "\"supports\": [");
            for (i = 0; i <= ANCF_MAX_SUPPORTS; i++)
                strcat(many, i ? ", {\"at\": \"start\", \"type\": \"pinned\"}"
                               : "{\"at\": \"start\", \"type\": \"pinned\"}");
            strcat(many, "]}");
            expect_error(many, NULL, 0, "t.json:2: supports: too many supports: 33 (the limit is 32)");
            free(many);
        }
    }
}

static void test_files(void)
{
    char path[] = "/tmp/ancf-scene-XXXXXX", err[ERR_MAX], want[ERR_MAX];
    ancf_scene_def d;
    int fd = mkstemp(path);
    FILE *f;
    ENSURE(ancf_scene_load_file("/nonexistent/x.json", NULL, 0, &d, err, sizeof err) == ANCF_ERR_IO);
    ENSURE(strcmp(err, "/nonexistent/x.json: cannot open: No such file or directory") == 0);
    ENSURE(ancf_scene_load_file("/", NULL, 0, &d, err, sizeof err) == ANCF_ERR_IO);
    ENSURE(strcmp(err, "/: cannot read: Is a directory") == 0);
    if (fd < 0 || !(f = fdopen(fd, "wb"))) {
        ENSURE(fd >= 0);
        return;
    }
    fwrite("{\"name\":\n\"a\0b\"}", 1, 15, f);
    fclose(f);
    ENSURE(ancf_scene_load_file(path, NULL, 0, &d, err, sizeof err) == ANCF_ERR_INVALID);
    snprintf(want, sizeof want, "%s:2: syntax error: NUL byte in the file", path);
    ENSURE(strcmp(err, want) == 0);
    remove(path);
}

/* Each bad-input case, loaded in-process, fails with the line in its .expected file. */
static void test_cases(int n, char **cases)
{
    int i;
    for (i = 0; i < n; i++) {
        char expected_path[1024], want[ERR_MAX] = "", err[ERR_MAX];
        ancf_scene_def d;
        FILE *f;
        size_t len;
        snprintf(expected_path, sizeof expected_path, "%.*s.expected",
                 (int)(strlen(cases[i]) - 5), cases[i]);
        f = fopen(expected_path, "rb");
        if (!f) {
            fprintf(stderr, "cannot open %s\n", expected_path);
            test_failures++;
            continue;
        }
        len = fread(want, 1, sizeof want - 1, f);
        fclose(f);
        want[len] = '\0';
        if (len && want[len - 1] == '\n') want[len - 1] = '\0';
        ENSURE(ancf_scene_load_file(cases[i], NULL, 0, &d, err, sizeof err) == ANCF_ERR_INVALID);
        if (strcmp(err, want) != 0) {
            fprintf(stderr, "%s:\n  want: %s\n  got:  %s\n", cases[i], want, err);
            test_failures++;
        }
    }
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s GOOD_SCENE [CASE.json...]\n", argv[0]);
        return 2;
    }
    test_full_scene();
    test_defaults_and_derived();
    test_presets_and_circle();
    test_overrides(argv[1]);
    test_lines();
    test_robustness();
    test_limits();
    test_files();
    test_cases(argc - 2, argv + 2);
    TEST_EXIT();
}
