/* libFuzzer target: the scene loader on arbitrary bytes, with and without overrides. It must
   return a status and one error line, never crash, hang or leak (run under ASan/UBSan). */
#include <stdint.h>
#include <string.h>

#include "core/alloc.h"
#include "io/scene_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The loader takes NUL-terminated text: the first line (if any) before a 0x01 byte is
       used as one override "path=value", the rest as the scene text. */
    char *buf = ancf_malloc(size + 1);
    if (!buf) return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';
    const char *text = buf;
    const char *ov[1];
    int n_ov = 0;
    char *sep = memchr(buf, 0x01, size);
    if (sep) {
        *sep = '\0';
        ov[0] = buf;
        n_ov = 1;
        text = sep + 1;
    }
    ancf_scene_def def;
    char err[512];
    err[0] = '\0';
    const ancf_status st = ancf_scene_load_string(text, "fuzz.json", ov, n_ov, &def, err, sizeof err);
    if (st != ANCF_OK && err[0] == '\0') __builtin_trap(); /* every failure names its cause */
    ancf_free(buf);
    return 0;
}
