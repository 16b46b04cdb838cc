/* Writes the .mat seeds of tests/fuzz/corpus/demos_mat (run by make_corpus.sh):
 * the three layouts readDemosMat accepts, on a few synthetic samples, in MAT 5
 * form, plain and zlib-compressed. No LASA data: the points are made up here. */
#include <matio.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static matvar_t* matrix(const char* name, size_t rows, size_t cols, double first) {
  size_t dims[2] = {rows, cols};
  double* v = malloc(rows * cols * sizeof(double));
  for (size_t k = 0; k < rows * cols; ++k) v[k] = first - 0.5 * (double)k;
  matvar_t* m = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v, 0);
  free(v);  /* Mat_VarCreate copied it (no MAT_F_DONT_COPY_DATA) */
  return m;
}

static int write(const char* path, int layout, enum matio_compression z) {
  mat_t* mat = Mat_CreateVer(path, NULL, MAT_FT_MAT5);
  if (!mat) return 1;
  size_t cellDims[2] = {1, 2};
  matvar_t* cell = Mat_VarCreate(layout == 2 ? "data" : "demos", MAT_C_CELL, MAT_T_CELL, 2, cellDims, NULL, 0);
  for (int d = 0; d < 2; ++d) {
    matvar_t* demo;
    if (layout == 0) { /* LASA 2.0: struct with pos (2 x T), t (1 x T) and vel (2 x T) */
      size_t structDims[2] = {1, 1};
      const char* fields[3] = {"pos", "t", "vel"};
      demo = Mat_VarCreateStruct(NULL, 2, structDims, fields, 3);
      Mat_VarSetStructFieldByName(demo, "pos", 0, matrix(NULL, 2, 4, 3.0 + d));
      Mat_VarSetStructFieldByName(demo, "t", 0, matrix(NULL, 1, 4, 0.0));
      Mat_VarSetStructFieldByName(demo, "vel", 0, matrix(NULL, 2, 4, -5.0));
    } else if (layout == 1) { /* SEDS: a bare 2 x T matrix, timed by dt */
      demo = matrix(NULL, 2, 3, 2.0 + d);
    } else { /* ds-opt: [positions; velocities], 6 x T */
      demo = matrix(NULL, 6, 2, 1.0 + d);
    }
    Mat_VarSetCell(cell, d, demo);
  }
  int bad = Mat_VarWrite(mat, cell, z);
  Mat_VarFree(cell);
  if (layout == 1) {
    size_t one[2] = {1, 1};
    double dt = 0.1;
    matvar_t* v = Mat_VarCreate("dt", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &dt, 0);
    bad |= Mat_VarWrite(mat, v, z);
    Mat_VarFree(v);
  }
  Mat_Close(mat);
  return bad;
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const char* names[3] = {"lasa_struct", "seds_bare", "dsopt_stacked"};
  char path[4096];
  for (int layout = 0; layout < 3; ++layout) {
    snprintf(path, sizeof path, "%s/%s.mat", argv[1], names[layout]);
    if (write(path, layout, MAT_COMPRESSION_NONE)) return 1;
    snprintf(path, sizeof path, "%s/%s_zlib.mat", argv[1], names[layout]);
    if (write(path, layout, MAT_COMPRESSION_ZLIB)) return 1;
  }
  return 0;
}
