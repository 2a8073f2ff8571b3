/* Corpus replay of the libFuzzer targets without libFuzzer: every file of the given corpus directories through
 * LLVMFuzzerTestOneInput once (and the empty input). Built by GCC in the host tree and in the Linux cross trees, so
 * the corpus also runs on big-endian MIPS and armhf under qemu (`make test-cross`); mutation is libFuzzer's job
 * (`make fuzz`, tests/hil/fuzz/CMakeLists.txt). Any crash or trap fails the run.
 *   replay_X CORPUS_DIR... */
#define _XOPEN_SOURCE 700
#define _FILE_OFFSET_BITS 64 /* readdir on 32-bit targets (qemu-arm, qemu-mips) over 64-bit inode numbers */

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *b;
    long n;
    if (f == NULL) {
        return 0;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return 0;
    }
    b = malloc(n > 0 ? (size_t)n : 1u);
    if (b == NULL || fread(b, 1, (size_t)n, f) != (size_t)n) {
        fprintf(stderr, "replay: cannot read %s\n", path);
        exit(2);
    }
    fclose(f);
    LLVMFuzzerTestOneInput(b, (size_t)n);
    free(b);
    return 1;
}

int main(int argc, char **argv)
{
    int i, files = 0;
    for (i = 1; i < argc; ++i) {
        DIR *d = opendir(argv[i]);
        struct dirent *e;
        if (d == NULL) {
            fprintf(stderr, "replay: cannot open corpus %s\n", argv[i]);
            return 2;
        }
        errno = 0;
        while ((e = readdir(d)) != NULL) {
            char path[4096];
            if (e->d_name[0] == '.') {
                continue;
            }
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            files += replay_file(path);
            errno = 0;
        }
        if (errno != 0) {
            fprintf(stderr, "replay: reading %s: %s\n", argv[i], strerror(errno));
            return 2;
        }
        closedir(d);
    }
    if (files == 0) {
        fprintf(stderr, "replay: empty corpus\n");
        return 2;
    }
    LLVMFuzzerTestOneInput(NULL, 0);
    printf("replay: %d corpus inputs, no crash\n", files);
    return 0;
}
