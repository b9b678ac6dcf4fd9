/* Build-time tool: writes a C source defining an array with a file's bytes and its size;
   "text" mode makes it a NUL-terminated const char string (shaders), else const unsigned char
   (the font). */
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc < 4 || argc > 5 || (argc == 5 && strcmp(argv[4], "text") != 0)) {
        fprintf(stderr, "usage: embed_bin INPUT OUTPUT.c SYMBOL [text]\n");
        return 2;
    }
    const int text = argc == 5;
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
    const char *type = text ? "char" : "unsigned char";
    fprintf(out, "/* Generated from %s by embed_bin; do not edit. */\n", argv[1]);
    fprintf(out, "extern const %s %s[];\nextern const unsigned long %s_size;\n", type, argv[3], argv[3]);
    fprintf(out, "const %s %s[] = {\n", type, argv[3]);
    int c;
    unsigned long n = 0;
    while ((c = fgetc(in)) != EOF) fprintf(out, "%d,%s", c, (++n % 24) ? "" : "\n");
    fprintf(out, "0};\nconst unsigned long %s_size = %luUL;\n", argv[3], n);
    const int rd_err = ferror(in);
    fclose(in);
    if (rd_err) {
        fprintf(stderr, "%s: read error\n", argv[1]);
        fclose(out);
        return 1;
    }
    return fclose(out) == 0 ? 0 : 1;
}
