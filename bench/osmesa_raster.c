/* osmesa_raster: the "direct OpenGL" peer of bench/raster.
 *
 * Mesa's llvmpipe driven through plain OpenGL, with no toolkit in between: the mesh goes
 * into one interleaved vertex buffer (position, normal, RGBA) plus one index buffer, and
 * each frame is glClear + one glDrawElements + glFinish into a W x H RGBA OSMesa buffer
 * with a 24-bit depth buffer. Smooth (Gouraud) shading with one directional light fixed
 * in eye space (a headlight), two-sided lighting, per-vertex colours through
 * GL_COLOR_MATERIAL, depth test, opaque, no culling.
 *
 * The camera is given explicitly, with vtkCamera's meaning (perspective, vertical view
 * angle in degrees), so that this program, VTK and strata draw the same picture; the
 * near and far planes enclose the mesh's bounding sphere, as VTK's clipping range encloses
 * its bounds. Frame 0 is the warm-up (shader compilation, buffer upload); frames 1..N are
 * timed, the camera turning by +-0.5 degrees about the view-up axis through the focal
 * point on alternate frames so that every frame is really drawn and stays within half a
 * degree of the given camera.
 *
 * Input: a raw mesh as bench/vtk_render.py --dump-raw writes it (little-endian):
 *   uint32 nverts, uint32 ntris,
 *   float32 pos[3 nverts], float32 normal[3 nverts], uint8 rgba[4 nverts], uint32 idx[3 ntris]
 *
 * Prints one JSON line: {"peer": "opengl+llvmpipe", "triangles", "first_s", "frames",
 * "peer_s" (median), "mean_s", "covered_px", "renderer", "lp_num_threads"}.
 * Optionally writes the last frame as a binary PPM (top row first).
 *
 * usage: osmesa_raster MESH.raw --camera px,py,pz,fx,fy,fz,ux,uy,uz,angle
 *                      [--frames N] [--size WxH] [--ppm OUT.ppm]
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const double kPi = 3.14159265358979323846;

typedef struct {
  float pos[3];
  float nrm[3];
  uint8_t rgba[4];
} Vertex; /* 28 bytes, interleaved */

static double seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int compare_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static void usage(const char* prog) {
  fprintf(stderr,
          "usage: %s MESH.raw --camera px,py,pz,fx,fy,fz,ux,uy,uz,angle "
          "[--frames N] [--size WxH] [--ppm OUT.ppm]\n",
          prog);
}

static int read_all(FILE* f, void* dst, size_t size, size_t count) {
  return fread(dst, size, count, f) == count;
}

/* Normalizes v in place; returns its former length. */
static double normalize(double v[3]) {
  double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0) {
    v[0] /= len;
    v[1] /= len;
    v[2] /= len;
  }
  return len;
}

static void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Column-major look-at matrix, as gluLookAt builds it. */
static void look_at(const double eye[3], const double at[3], const double up_in[3], GLdouble m[16]) {
  double f[3] = {at[0] - eye[0], at[1] - eye[1], at[2] - eye[2]};
  normalize(f);
  double up[3] = {up_in[0], up_in[1], up_in[2]};
  double s[3], u[3];
  cross(f, up, s);
  normalize(s);
  cross(s, f, u);
  memset(m, 0, 16 * sizeof(GLdouble));
  m[0] = s[0]; m[4] = s[1]; m[8] = s[2];
  m[1] = u[0]; m[5] = u[1]; m[9] = u[2];
  m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
  m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
  m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
  m[15] = 1;
}

/* Rotates p about the axis through c along unit vector k by angle a (Rodrigues). */
static void rotate_about(const double p[3], const double c[3], const double k[3], double a, double out[3]) {
  double v[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  double kxv[3];
  cross(k, v, kxv);
  double kdv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  double ca = cos(a), sa = sin(a);
  for (int i = 0; i < 3; i++) out[i] = c[i] + v[i] * ca + kxv[i] * sa + k[i] * kdv * (1 - ca);
}

int main(int argc, char** argv) {
  const char* mesh_path = NULL;
  const char* ppm_path = NULL;
  int frames = 10, width = 1280, height = 1024, have_camera = 0;
  double cam[10];
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      usage(argv[0]);
      return 0;
    } else if (!strcmp(argv[i], "--camera") && i + 1 < argc) {
      const char* s = argv[++i];
      int n = 0, used = 0;
      while (n < 10 && sscanf(s, "%lf%n", &cam[n], &used) == 1) {
        n++;
        s += used;
        if (*s == ',') s++;
      }
      if (n != 10 || *s) {
        fprintf(stderr, "osmesa_raster: --camera needs 10 comma-separated numbers\n");
        return 2;
      }
      have_camera = 1;
    } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) {
      frames = atoi(argv[++i]);
    } else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
      if (sscanf(argv[++i], "%dx%d", &width, &height) != 2) {
        fprintf(stderr, "osmesa_raster: --size needs WxH\n");
        return 2;
      }
    } else if (!strcmp(argv[i], "--ppm") && i + 1 < argc) {
      ppm_path = argv[++i];
    } else if (argv[i][0] != '-' && !mesh_path) {
      mesh_path = argv[i];
    } else {
      usage(argv[0]);
      return 2;
    }
  }
  if (!mesh_path || !have_camera || frames < 1 || width < 1 || height < 1) {
    usage(argv[0]);
    return 2;
  }

  FILE* f = fopen(mesh_path, "rb");
  if (!f) {
    perror(mesh_path);
    return 1;
  }
  uint32_t header[2];
  if (!read_all(f, header, sizeof header[0], 2)) {
    fprintf(stderr, "osmesa_raster: %s: no header\n", mesh_path);
    return 1;
  }
  size_t nverts = header[0], ntris = header[1];
  float* pos = malloc(nverts * 12);
  float* nrm = malloc(nverts * 12);
  uint8_t* rgba = malloc(nverts * 4);
  uint32_t* idx = malloc(ntris * 12);
  Vertex* verts = malloc(nverts * sizeof(Vertex));
  if (!pos || !nrm || !rgba || !idx || !verts) {
    fprintf(stderr, "osmesa_raster: out of memory\n");
    return 1;
  }
  if (!read_all(f, pos, 12, nverts) || !read_all(f, nrm, 12, nverts) || !read_all(f, rgba, 4, nverts) ||
      !read_all(f, idx, 12, ntris)) {
    fprintf(stderr, "osmesa_raster: %s: file too short for %zu vertices and %zu triangles\n", mesh_path, nverts,
            ntris);
    return 1;
  }
  fclose(f);
  for (size_t t = 0; t < 3 * ntris; t++)
    if (idx[t] >= nverts) {
      fprintf(stderr, "osmesa_raster: %s: index %u out of range\n", mesh_path, idx[t]);
      return 1;
    }
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (size_t v = 0; v < nverts; v++)
    for (int k = 0; k < 3; k++) {
      double x = pos[3 * v + k];
      lo[k] = x < lo[k] ? x : lo[k];
      hi[k] = x > hi[k] ? x : hi[k];
    }
  for (size_t v = 0; v < nverts; v++) {
    memcpy(verts[v].pos, pos + 3 * v, 12);
    memcpy(verts[v].nrm, nrm + 3 * v, 12);
    memcpy(verts[v].rgba, rgba + 4 * v, 4);
  }
  free(pos);
  free(nrm);
  free(rgba);

  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx) {
    fprintf(stderr, "osmesa_raster: OSMesaCreateContextExt failed\n");
    return 1;
  }
  uint8_t* image = malloc((size_t)width * height * 4);
  if (!image || !OSMesaMakeCurrent(ctx, image, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "osmesa_raster: OSMesaMakeCurrent failed\n");
    return 1;
  }

  GLuint buffers[2];
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(nverts * sizeof(Vertex)), verts, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(ntris * 12), idx, GL_STATIC_DRAW);
  free(verts);
  free(idx);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), (const void*)offsetof(Vertex, pos));
  glNormalPointer(GL_FLOAT, sizeof(Vertex), (const void*)offsetof(Vertex, nrm));
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), (const void*)offsetof(Vertex, rgba));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glClearColor(0.32f, 0.34f, 0.43f, 1.0f);

  /* vtkCamera's perspective projection: vertical view angle, symmetric frustum. */
  double center[3], radius = 0, dir[3] = {cam[3] - cam[0], cam[4] - cam[1], cam[5] - cam[2]};
  normalize(dir);
  for (int k = 0; k < 3; k++) {
    center[k] = 0.5 * (lo[k] + hi[k]);
    radius += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
  }
  radius = 1.02 * sqrt(radius) + 1e-12;
  double depth = (center[0] - cam[0]) * dir[0] + (center[1] - cam[1]) * dir[1] + (center[2] - cam[2]) * dir[2];
  double zfar = depth + radius, znear = depth - radius;
  if (zfar <= 0) {
    fprintf(stderr, "osmesa_raster: the mesh is behind the camera\n");
    return 1;
  }
  if (znear < 1e-3 * zfar) znear = 1e-3 * zfar;
  double aspect = (double)width / height;
  double top = znear * tan(cam[9] * kPi / 360.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * aspect, top * aspect, -top, top, znear, zfar);

  const double eye0[3] = {cam[0], cam[1], cam[2]}, at[3] = {cam[3], cam[4], cam[5]};
  double up[3] = {cam[6], cam[7], cam[8]};
  normalize(up);
  const GLfloat headlight[4] = {0.0f, 0.0f, 1.0f, 0.0f}; /* towards the viewer, in eye space */

  double* times = malloc(sizeof(double) * (size_t)(frames + 1));
  for (int frame = 0; frame <= frames; frame++) {
    double eye[3];
    double turn = frame == 0 ? 0.0 : (frame % 2 ? 0.5 : -0.5) * kPi / 180.0;
    rotate_about(eye0, at, up, turn, eye);
    GLdouble view[16];
    look_at(eye, at, up, view);
    double t0 = seconds();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, headlight);
    glMultMatrixd(view);
    glDrawElements(GL_TRIANGLES, (GLsizei)(3 * ntris), GL_UNSIGNED_INT, 0);
    glFinish();
    times[frame] = seconds() - t0;
  }
  GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    fprintf(stderr, "osmesa_raster: GL error 0x%x\n", error);
    return 1;
  }
  double sum = 0;
  for (int i = 1; i <= frames; i++) sum += times[i];
  double first = times[0];
  qsort(times + 1, (size_t)frames, sizeof(double), compare_double);
  double median = frames % 2 ? times[1 + frames / 2] : 0.5 * (times[frames / 2] + times[frames / 2 + 1]);

  /* Coverage: pixels that differ from the clear colour (the buffer holds the bottom row first). */
  GLfloat clear[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  uint8_t bg[4];
  for (int k = 0; k < 4; k++) bg[k] = (uint8_t)lrintf(clear[k] * 255.0f);
  size_t covered = 0;
  for (size_t p = 0; p < (size_t)width * height; p++) {
    const uint8_t* px = image + 4 * p;
    if (px[0] != bg[0] || px[1] != bg[1] || px[2] != bg[2]) covered++;
  }
  if (ppm_path) {
    FILE* o = fopen(ppm_path, "wb");
    if (!o) {
      perror(ppm_path);
      return 1;
    }
    fprintf(o, "P6\n%d %d\n255\n", width, height);
    for (int y = height - 1; y >= 0; y--)
      for (int x = 0; x < width; x++) fwrite(image + ((size_t)y * width + x) * 4, 1, 3, o);
    fclose(o);
  }
  const char* threads = getenv("LP_NUM_THREADS");
  printf("{\"peer\": \"opengl+llvmpipe\", \"triangles\": %zu, \"first_s\": %.5f, \"frames\": %d, \"peer_s\": %.5f, "
         "\"mean_s\": %.5f, \"covered_px\": %zu, \"renderer\": \"%s\", \"lp_num_threads\": \"%s\"}\n",
         ntris, first, frames, median, sum / frames, covered, (const char*)glGetString(GL_RENDERER),
         threads ? threads : "");
  free(times);
  free(image);
  OSMesaDestroyContext(ctx);
  return 0;
}
