/* Build-time tool: writes a C source defining a NUL-terminated char array with a file's bytes. */
#include <stdio.h>

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: embed_file INPUT OUTPUT.c SYMBOL\n");
        return 2;
    }
    FILE *in = fopen(argv[1], "rb");
    if (!in) {
        perror(argv[1]);
        return 1;
    }
    FILE *out = fopen(argv[2], "w");
    if (!out) {
        perror(argv[2]);
        fclose(in);
        return 1;
    }
    fprintf(out, "/* Generated from %s by embed_file; do not edit. */\n", argv[1]);
    fprintf(out, "extern const char %s[];\nconst char %s[] = {\n", argv[3], argv[3]);
    int c, n = 0;
    while ((c = fgetc(in)) != EOF) fprintf(out, "%d,%s", c, (++n % 20) ? "" : "\n");
    fprintf(out, "0};\n");
    fclose(in);
    return fclose(out) == 0 ? 0 : 1;
}
