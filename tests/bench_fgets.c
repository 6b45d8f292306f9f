/* tests/bench_fgets.c - the text path's floor: the original's own technique in plain C.
 *
 * fgets a line, sscanf its key, and for *MESH_NUMVERTEX, *MESH_NUMFACES, *MESH_VERTEX
 * and *MESH_FACE sscanf the numbers into arrays sized from the counts, as the
 * original's section 1.3 does (every *GEOMOBJECT's mesh, no checks beyond the counts).
 * tests/bench_text.sh times it against the steps' loaders on the same big file.
 * Prints the totals so the work cannot be optimised away.
 *
 *   bench_fgets FILE.ASE
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct { float x, y, z; } Vertex;
typedef struct { int a, b, c; } Face;

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: bench_fgets FILE.ASE\n");
        return 2;
    }
    FILE* f = fopen(argv[1], "r");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    char line[1024], key[64];
    Vertex* vertices = NULL;
    Face* faces = NULL;
    int numVertex = 0, numFace = 0, meshes = 0;
    long totalVertices = 0, totalFaces = 0;
    double sum = 0;
    while (fgets(line, sizeof line, f)) {
        if (sscanf(line, "%63s", key) != 1) continue;
        if (strcmp(key, "*MESH_NUMVERTEX") == 0) {
            sscanf(line, "%*s %d", &numVertex);
            free(vertices);
            vertices = (Vertex*)calloc((size_t)(numVertex > 0 ? numVertex : 1), sizeof(Vertex));
            ++meshes;
        } else if (strcmp(key, "*MESH_NUMFACES") == 0) {
            sscanf(line, "%*s %d", &numFace);
            free(faces);
            faces = (Face*)calloc((size_t)(numFace > 0 ? numFace : 1), sizeof(Face));
        } else if (strcmp(key, "*MESH_VERTEX") == 0) {
            int i;
            float x, y, z;
            if (sscanf(line, "%*s %d %f %f %f", &i, &x, &y, &z) == 4 && i >= 0 && i < numVertex) {
                vertices[i].x = x, vertices[i].y = z, vertices[i].z = y; /* Max's x, z, y */
                sum += x;
                ++totalVertices;
            }
        } else if (strcmp(key, "*MESH_FACE") == 0) {
            int i, a, b, c;
            if (sscanf(line, "%*s %d: A: %d B: %d C: %d", &i, &a, &b, &c) == 4 && i >= 0 && i < numFace) {
                faces[i].a = a, faces[i].b = c, faces[i].c = b; /* a, c, b */
                ++totalFaces;
            }
        }
    }
    fclose(f);
    printf("%d meshes, %ld vertices, %ld faces (x sum %.1f)\n", meshes, totalVertices, totalFaces, sum);
    free(vertices);
    free(faces);
    return 0;
}
