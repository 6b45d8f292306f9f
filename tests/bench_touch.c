/* tests/bench_touch.c - the floor of any loader: BYTES of new memory, written once.
 *
 * A loader that fills the model's arrays, however it reads the file, must at least
 * get that much fresh memory from the system and write it. tests/bench_text.sh runs
 * this with the size of the arrays the binary load makes (the model's and the render
 * arrays) to show how close the binary load is to that floor on this machine.
 * Prints a byte of it so the work cannot be optimised away.
 *
 *   bench_touch BYTES
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: bench_touch BYTES\n");
        return 2;
    }
    size_t bytes = strtoull(argv[1], NULL, 10);
    if (bytes == 0 || bytes > ((size_t)1 << 34)) {
        fprintf(stderr, "bench_touch: BYTES must be between 1 and 2^34\n");
        return 2;
    }
    unsigned char* memory = malloc(bytes);
    if (!memory) {
        perror("malloc");
        return 1;
    }
    memset(memory, 1, bytes);
    printf("%zu bytes written, the last is %d\n", bytes, memory[bytes - 1]);
    free(memory);
    return 0;
}
