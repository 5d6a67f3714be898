/*
 * sdfbench: the native GPU benchmark of sdfgraph. Renders each scene file written by
 * `sdfgraph bench --export-gpu` (the compiler's webgl2 shader plus every uniform value) into an
 * offscreen framebuffer through EGL and OpenGL ES 3 with no display, and reports milliseconds per
 * frame (GL timer queries when the driver has EXT_disjoint_timer_query, else the median of
 * glFinish-timed frames) and, for the countEvals scene files, the distance evaluations per pixel.
 * Scene files of the reference comparison (mode editor, shadertoy or reference: `sdfgraph bench
 * --export-gpu` writes them to bench/gpu/reference/) are tabled per preset with their ratios to the
 * hand-written reference, frame time and compile + first frame; -r runs every file that many rounds,
 * in turn, and keeps each file's best.
 *
 * EGL and GLES are loaded at run time (dlopen) from the system libraries, so building needs only a
 * C compiler: cc -O2 -o sdfbench sdfbench.c -ldl. The few EGL/GL names used are declared below with
 * their values from the Khronos registry (egl.h, gl3.h, gl2ext.h).
 *
 * usage: sdfbench [-n FRAMES] [-r ROUNDS] [-w] [-o TABLE.md] SCENE.txt...
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- EGL (egl.h, eglext.h) ---------------------------------------------------------------- */
typedef void *EGLDisplay, *EGLConfig, *EGLContext, *EGLSurface, *EGLDeviceEXT;
typedef int32_t EGLint;
typedef unsigned int EGLBoolean, EGLenum;
#define EGL_NONE 0x3038
#define EGL_SURFACE_TYPE 0x3033
#define EGL_PBUFFER_BIT 0x0001
#define EGL_RENDERABLE_TYPE 0x3040
#define EGL_OPENGL_ES3_BIT 0x0040
#define EGL_RED_SIZE 0x3024
#define EGL_GREEN_SIZE 0x3023
#define EGL_BLUE_SIZE 0x3022
#define EGL_ALPHA_SIZE 0x3021
#define EGL_OPENGL_ES_API 0x30A0
#define EGL_CONTEXT_MAJOR_VERSION 0x3098
#define EGL_CONTEXT_MINOR_VERSION 0x30FB
#define EGL_WIDTH 0x3057
#define EGL_HEIGHT 0x3056
#define EGL_VENDOR 0x3053
#define EGL_VERSION 0x3054
#define EGL_EXTENSIONS 0x3055
#define EGL_PLATFORM_DEVICE_EXT 0x313F
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD

static void *(*eglGetProcAddress_)(const char *);
static EGLDisplay (*eglGetDisplay_)(void *);
static EGLBoolean (*eglInitialize_)(EGLDisplay, EGLint *, EGLint *);
static EGLBoolean (*eglChooseConfig_)(EGLDisplay, const EGLint *, EGLConfig *, EGLint, EGLint *);
static EGLBoolean (*eglBindAPI_)(EGLenum);
static EGLContext (*eglCreateContext_)(EGLDisplay, EGLConfig, EGLContext, const EGLint *);
static EGLSurface (*eglCreatePbufferSurface_)(EGLDisplay, EGLConfig, const EGLint *);
static EGLBoolean (*eglMakeCurrent_)(EGLDisplay, EGLSurface, EGLSurface, EGLContext);
static const char *(*eglQueryString_)(EGLDisplay, EGLint);
static EGLint (*eglGetError_)(void);
static EGLBoolean (*eglTerminate_)(EGLDisplay);
static EGLBoolean (*eglQueryDevicesEXT_)(EGLint, EGLDeviceEXT *, EGLint *);
static EGLDisplay (*eglGetPlatformDisplayEXT_)(EGLenum, void *, const EGLint *);

/* ---- OpenGL ES 3 (gl3.h, gl2ext.h) ---------------------------------------------------------- */
typedef unsigned int GLenum, GLuint, GLbitfield;
typedef int GLint, GLsizei;
typedef float GLfloat;
typedef char GLchar;
typedef unsigned char GLubyte;
typedef uint64_t GLuint64;
#define GL_FRAGMENT_SHADER 0x8B30
#define GL_VERTEX_SHADER 0x8B31
#define GL_COMPILE_STATUS 0x8B81
#define GL_LINK_STATUS 0x8B82
#define GL_ACTIVE_UNIFORMS 0x8B86
#define GL_FRAMEBUFFER 0x8D40
#define GL_RENDERBUFFER 0x8D41
#define GL_COLOR_ATTACHMENT0 0x8CE0
#define GL_FRAMEBUFFER_COMPLETE 0x8CD5
#define GL_RGBA8 0x8058
#define GL_RGBA 0x1908
#define GL_UNSIGNED_BYTE 0x1401
#define GL_TRIANGLES 0x0004
#define GL_VENDOR 0x1F00
#define GL_RENDERER 0x1F01
#define GL_VERSION 0x1F02
#define GL_EXTENSIONS 0x1F03
#define GL_NUM_EXTENSIONS 0x821D
#define GL_FLOAT 0x1406
#define GL_FLOAT_VEC2 0x8B50
#define GL_FLOAT_VEC3 0x8B51
#define GL_FLOAT_VEC4 0x8B52
#define GL_INT 0x1404
#define GL_BOOL 0x8B56
#define GL_TIME_ELAPSED_EXT 0x88BF
#define GL_QUERY_RESULT 0x8866
#define GL_GPU_DISJOINT_EXT 0x8FBB

#define GL_FUNCS(X) \
  X(GLuint, glCreateShader, (GLenum)) \
  X(void, glShaderSource, (GLuint, GLsizei, const GLchar *const *, const GLint *)) \
  X(void, glCompileShader, (GLuint)) \
  X(void, glGetShaderiv, (GLuint, GLenum, GLint *)) \
  X(void, glGetShaderInfoLog, (GLuint, GLsizei, GLsizei *, GLchar *)) \
  X(GLuint, glCreateProgram, (void)) \
  X(void, glAttachShader, (GLuint, GLuint)) \
  X(void, glLinkProgram, (GLuint)) \
  X(void, glGetProgramiv, (GLuint, GLenum, GLint *)) \
  X(void, glGetProgramInfoLog, (GLuint, GLsizei, GLsizei *, GLchar *)) \
  X(void, glUseProgram, (GLuint)) \
  X(void, glDeleteProgram, (GLuint)) \
  X(void, glDeleteShader, (GLuint)) \
  X(void, glGetActiveUniform, (GLuint, GLuint, GLsizei, GLsizei *, GLint *, GLenum *, GLchar *)) \
  X(GLint, glGetUniformLocation, (GLuint, const GLchar *)) \
  X(void, glUniform1fv, (GLint, GLsizei, const GLfloat *)) \
  X(void, glUniform2fv, (GLint, GLsizei, const GLfloat *)) \
  X(void, glUniform3fv, (GLint, GLsizei, const GLfloat *)) \
  X(void, glUniform4fv, (GLint, GLsizei, const GLfloat *)) \
  X(void, glUniform1i, (GLint, GLint)) \
  X(void, glGenFramebuffers, (GLsizei, GLuint *)) \
  X(void, glBindFramebuffer, (GLenum, GLuint)) \
  X(void, glGenRenderbuffers, (GLsizei, GLuint *)) \
  X(void, glBindRenderbuffer, (GLenum, GLuint)) \
  X(void, glRenderbufferStorage, (GLenum, GLenum, GLsizei, GLsizei)) \
  X(void, glFramebufferRenderbuffer, (GLenum, GLenum, GLenum, GLuint)) \
  X(GLenum, glCheckFramebufferStatus, (GLenum)) \
  X(void, glViewport, (GLint, GLint, GLsizei, GLsizei)) \
  X(void, glDrawArrays, (GLenum, GLint, GLsizei)) \
  X(void, glFinish, (void)) \
  X(void, glReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *)) \
  X(const GLubyte *, glGetString, (GLenum)) \
  X(const GLubyte *, glGetStringi, (GLenum, GLuint)) \
  X(void, glGetIntegerv, (GLenum, GLint *)) \
  X(GLenum, glGetError, (void)) \
  X(void, glGenQueries, (GLsizei, GLuint *)) \
  X(void, glBeginQuery, (GLenum, GLuint)) \
  X(void, glEndQuery, (GLenum))

#define DECLARE(ret, name, args) static ret(*name) args;
GL_FUNCS(DECLARE)
static void (*glGetQueryObjectui64vEXT_)(GLuint, GLenum, GLuint64 *);

static void die(const char *what) {
  fprintf(stderr, "sdfbench: %s\n", what);
  exit(1);
}

static void *lib_symbol(void *lib, const char *name) {
  void *f = eglGetProcAddress_ ? eglGetProcAddress_(name) : NULL;
  if (!f && lib) f = dlsym(lib, name);
  return f;
}

/* Loads libEGL and libGLESv2 and every function above. */
static void load(void) {
  void *egl = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!egl) egl = dlopen("libEGL.so", RTLD_NOW | RTLD_GLOBAL);
  if (!egl) die("cannot load libEGL.so.1 (install libegl1 and a driver)");
  void *gles = dlopen("libGLESv2.so.2", RTLD_NOW | RTLD_GLOBAL);
  if (!gles) gles = dlopen("libGLESv2.so", RTLD_NOW | RTLD_GLOBAL);
  eglGetProcAddress_ = (void *(*)(const char *))dlsym(egl, "eglGetProcAddress");
#define EGLF(name) name##_ = (__typeof__(name##_))dlsym(egl, #name)
  EGLF(eglGetDisplay);
  EGLF(eglInitialize);
  EGLF(eglChooseConfig);
  EGLF(eglBindAPI);
  EGLF(eglCreateContext);
  EGLF(eglCreatePbufferSurface);
  EGLF(eglMakeCurrent);
  EGLF(eglQueryString);
  EGLF(eglGetError);
  EGLF(eglTerminate);
  if (!eglInitialize_ || !eglCreateContext_) die("libEGL lacks core functions");
  eglQueryDevicesEXT_ = (__typeof__(eglQueryDevicesEXT_))lib_symbol(egl, "eglQueryDevicesEXT");
  eglGetPlatformDisplayEXT_ = (__typeof__(eglGetPlatformDisplayEXT_))lib_symbol(egl, "eglGetPlatformDisplayEXT");
#define LOADGL(ret, name, args) \
  name = (ret(*) args)lib_symbol(gles, #name); \
  if (!name) die("missing GL function " #name);
  GL_FUNCS(LOADGL)
  glGetQueryObjectui64vEXT_ = (__typeof__(glGetQueryObjectui64vEXT_))lib_symbol(gles, "glGetQueryObjectui64vEXT");
}

/* A display with no window system: the first EGL device (NVIDIA, Mesa), else Mesa's surfaceless platform, else the default. */
static EGLDisplay open_display(const char **how) {
  EGLint major, minor;
  if (eglQueryDevicesEXT_ && eglGetPlatformDisplayEXT_) {
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (eglQueryDevicesEXT_(16, devices, &n) && n > 0) {
      for (EGLint i = 0; i < n; i++) {
        EGLDisplay d = eglGetPlatformDisplayEXT_(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
        if (d && eglInitialize_(d, &major, &minor)) {
          *how = "EGL device platform";
          return d;
        }
      }
    }
    EGLDisplay d = eglGetPlatformDisplayEXT_(EGL_PLATFORM_SURFACELESS_MESA, NULL, NULL);
    if (d && eglInitialize_(d, &major, &minor)) {
      *how = "EGL surfaceless platform";
      return d;
    }
  }
  EGLDisplay d = eglGetDisplay_(NULL);
  if (d && eglInitialize_(d, &major, &minor)) {
    *how = "EGL default display";
    return d;
  }
  die("no EGL display could be initialised");
  return NULL;
}

static void make_context(EGLDisplay dpy) {
  const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig_(dpy, attrs, &config, 1, &n) || n < 1) {
    const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
    if (!eglChooseConfig_(dpy, any, &config, 1, &n) || n < 1) die("no EGL config with OpenGL ES 3");
  }
  if (!eglBindAPI_(EGL_OPENGL_ES_API)) die("eglBindAPI(OpenGL ES) failed");
  const EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext ctx = eglCreateContext_(dpy, config, NULL, ctx_attrs);
  if (!ctx) die("eglCreateContext(OpenGL ES 3.0) failed");
  /* Rendering goes to our own framebuffer; a 1x1 pbuffer only where surfaceless contexts are missing. */
  if (!eglMakeCurrent_(dpy, NULL, NULL, ctx)) {
    const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface_(dpy, config, pb);
    if (!s || !eglMakeCurrent_(dpy, s, s, ctx)) die("eglMakeCurrent failed");
  }
}

/* ---- scene files ------------------------------------------------------------------------------ */
typedef struct {
  char name[64];
  int count;
  float *v;
} Uniform;

typedef struct {
  char name[128], mode[16];
  int width, height, count_evals, n_uniforms;
  Uniform uniforms[128];
  char *shader;
} Scene;

static char *read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
    fclose(f);
    free(buf);
    return NULL;
  }
  buf[n] = 0;
  fclose(f);
  *len = (size_t)n;
  return buf;
}

/* Parses the line format of packages/cli/src/bench/gpuExport.ts. */
static int parse_scene(char *text, Scene *s) {
  memset(s, 0, sizeof *s);
  char *line = text;
  if (strncmp(line, "sdfgraph-gpu 1\n", 15) != 0) return 0;
  while (line && *line) {
    char *next = strchr(line, '\n');
    if (next) *next++ = 0;
    if (strcmp(line, "shader") == 0) {
      s->shader = next;
      return s->shader != NULL;
    }
    if (!strncmp(line, "name ", 5)) snprintf(s->name, sizeof s->name, "%s", line + 5);
    else if (!strncmp(line, "mode ", 5)) snprintf(s->mode, sizeof s->mode, "%s", line + 5);
    else if (!strncmp(line, "size ", 5)) sscanf(line + 5, "%d %d", &s->width, &s->height);
    else if (!strncmp(line, "count ", 6)) s->count_evals = atoi(line + 6);
    else if (!strncmp(line, "u ", 2) && s->n_uniforms < 128) {
      Uniform *u = &s->uniforms[s->n_uniforms++];
      char *p = line + 2;
      int used = 0;
      sscanf(p, "%63s %d%n", u->name, &u->count, &used);
      p += used;
      u->v = calloc((size_t)(u->count > 0 ? u->count : 1), sizeof(float));
      for (int i = 0; i < u->count; i++) u->v[i] = strtof(p, &p);
    }
    line = next;
  }
  return 0;
}

/* ---- GL work ------------------------------------------------------------------------------------ */
static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static const char *VERTEX =
    "#version 300 es\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);\n"
    "  gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n";

/* Compiles src; from round 1 on a comment line after its first (#version) line makes the text new, so
   that no shader cache of the driver answers. */
static GLuint compile(GLenum type, const char *src, int round) {
  GLuint sh = glCreateShader(type);
  const char *eol = strchr(src, '\n');
  char note[32];
  snprintf(note, sizeof note, "// round %d\n", round);
  const char *parts[3] = {src, note, eol ? eol + 1 : ""};
  GLint lengths[3] = {eol ? (GLint)(eol + 1 - src) : (GLint)strlen(src), (GLint)strlen(note), -1};
  if (round > 0) glShaderSource(sh, 3, parts, lengths);
  else glShaderSource(sh, 1, &src, NULL);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    static char log[8192];
    glGetShaderInfoLog(sh, sizeof log, NULL, log);
    fprintf(stderr, "shader compile failed:\n%s\n", log);
    return 0;
  }
  return sh;
}

static GLuint link_program(const char *fragment, int round, double *ms) {
  double t0 = now_ms();
  GLuint vs = compile(GL_VERTEX_SHADER, VERTEX, round), fs = compile(GL_FRAGMENT_SHADER, fragment, round);
  if (!vs || !fs) return 0;
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  *ms = now_ms() - t0;
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (!ok) {
    static char log[8192];
    glGetProgramInfoLog(prog, sizeof log, NULL, log);
    fprintf(stderr, "program link failed:\n%s\n", log);
    return 0;
  }
  return prog;
}

/* Sets every active uniform from the scene file, by the type GL reports. */
static void set_uniforms(GLuint prog, const Scene *s) {
  GLint n = 0;
  glGetProgramiv(prog, GL_ACTIVE_UNIFORMS, &n);
  for (GLint i = 0; i < n; i++) {
    char name[128];
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(prog, (GLuint)i, sizeof name, NULL, &size, &type, name);
    char *bracket = strchr(name, '[');
    if (bracket) *bracket = 0;
    const Uniform *u = NULL;
    for (int k = 0; k < s->n_uniforms; k++)
      if (!strcmp(s->uniforms[k].name, name)) u = &s->uniforms[k];
    if (!u) {
      fprintf(stderr, "warning: %s: no value for uniform %s\n", s->name, name);
      continue;
    }
    GLint loc = glGetUniformLocation(prog, name);
    switch (type) {
      case GL_FLOAT: glUniform1fv(loc, u->count, u->v); break;
      case GL_FLOAT_VEC2: glUniform2fv(loc, u->count / 2, u->v); break;
      case GL_FLOAT_VEC3: glUniform3fv(loc, u->count / 3, u->v); break;
      case GL_FLOAT_VEC4: glUniform4fv(loc, u->count / 4, u->v); break;
      case GL_INT:
      case GL_BOOL: glUniform1i(loc, (GLint)u->v[0]); break;
      default: fprintf(stderr, "warning: uniform %s has an unhandled type 0x%x\n", name, type);
    }
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static int has_extension(const char *ext) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; i++)
    if (!strcmp((const char *)glGetStringi(GL_EXTENSIONS, (GLuint)i), ext)) return 1;
  return 0;
}

typedef struct {
  char name[128], mode[16];
  /* first_ms: from compileShader to the end of the first frame (glFinish), the user's wait for a new
     shader; compile_first_ms: that minus a frame (ms), the part a new shader adds. */
  double ms, compile_ms, first_ms, compile_first_ms, evals_mean;
  int evals_p95, timed_by_gpu, counted, width, height;
} Result;

static int cmp_uint(const void *a, const void *b) {
  unsigned x = *(const unsigned *)a, y = *(const unsigned *)b;
  return x < y ? -1 : x > y;
}

/* The result for (preset, mode, count file or not), or NULL. */
static const Result *find(const Result *rs, const int *ok, int n, const char *name, const char *mode, int counted) {
  for (int i = 0; i < n; i++)
    if (ok[i] && !strcmp(rs[i].name, name) && !strcmp(rs[i].mode, mode) && rs[i].counted == counted) return &rs[i];
  return NULL;
}

/* printf into one of a few static buffers (one per column of a table row). */
static const char *fmt(int slot, const char *f, double v) {
  static char buf[12][32];
  snprintf(buf[slot], sizeof buf[slot], f, v);
  return buf[slot];
}

/* Runs one scene file; returns 1 on success. */
static int run_scene(const char *path, int frames, int gpu_timer, int round, Result *r) {
  size_t len;
  char *text = read_file(path, &len);
  Scene s;
  if (!text || !parse_scene(text, &s)) {
    fprintf(stderr, "sdfbench: %s is not a scene file\n", path);
    return 0;
  }
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", s.name);
  snprintf(r->mode, sizeof r->mode, "%s", s.mode);
  r->counted = s.count_evals;
  r->width = s.width;
  r->height = s.height;
  double started = now_ms();
  GLuint prog = link_program(s.shader, round, &r->compile_ms);
  if (!prog) return 0;
  GLuint fbo, rb;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, s.width, s.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) die("framebuffer incomplete");
  glViewport(0, 0, s.width, s.height);
  glUseProgram(prog);
  set_uniforms(prog, &s);
  if (s.count_evals) {
    glDrawArrays(GL_TRIANGLES, 0, 3);
    size_t n = (size_t)s.width * (size_t)s.height;
    unsigned char *px = malloc(n * 4);
    unsigned *counts = malloc(n * sizeof(unsigned));
    glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, px);
    double sum = 0;
    for (size_t i = 0; i < n; i++) {
      counts[i] = px[4 * i] + 256u * px[4 * i + 1] + 65536u * px[4 * i + 2];
      sum += counts[i];
    }
    qsort(counts, n, sizeof(unsigned), cmp_uint);
    r->evals_mean = sum / (double)n;
    r->evals_p95 = (int)counts[(size_t)(0.95 * (double)n)];
    free(px);
    free(counts);
  } else {
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    r->first_ms = now_ms() - started;
    for (int i = 0; i < 2; i++) glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    double *ms = malloc(sizeof(double) * (size_t)frames);
    GLuint *queries = malloc(sizeof(GLuint) * (size_t)frames);
    if (gpu_timer) glGenQueries(frames, queries);
    for (int i = 0; i < frames; i++) {
      double t0 = now_ms();
      if (gpu_timer) glBeginQuery(GL_TIME_ELAPSED_EXT, queries[i]);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      if (gpu_timer) glEndQuery(GL_TIME_ELAPSED_EXT);
      glFinish();
      ms[i] = now_ms() - t0;
    }
    if (gpu_timer) {
      GLint disjoint = 0;
      glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
      if (!disjoint) {
        for (int i = 0; i < frames; i++) {
          GLuint64 ns = 0;
          glGetQueryObjectui64vEXT_(queries[i], GL_QUERY_RESULT, &ns);
          ms[i] = (double)ns / 1e6;
        }
        r->timed_by_gpu = 1;
      }
    }
    qsort(ms, (size_t)frames, sizeof(double), cmp_double);
    r->ms = ms[(frames - 1) / 2];
    r->compile_first_ms = r->first_ms - r->ms;
    free(ms);
    free(queries);
  }
  glDeleteProgram(prog);
  free(text);
  return 1;
}

static int is_reference_mode(const char *mode) {
  return !strcmp(mode, "editor") || !strcmp(mode, "shadertoy") || !strcmp(mode, "reference");
}

/* x / y to two places, or "-" where either is missing. */
static const char *ratio(int slot, const Result *x, const Result *y, int compile) {
  double a = x ? (compile ? x->compile_first_ms : x->ms) : 0, b = y ? (compile ? y->compile_first_ms : y->ms) : 0;
  return x && y && b > 0 ? fmt(slot, "%.2f", a / b) : "-";
}

/* The reference comparison: per preset the frame time and compile + first frame (first frame minus a
   frame) of its editor, shadertoy and hand-written shaders, and the ratios to the hand-written one. */
static void reference_table(FILE *f, const Result *rs, const int *ok, int n) {
  fprintf(f, "| preset | editor ms | shadertoy ms | reference ms | editor / reference | shadertoy / reference | editor compile + first ms | shadertoy | reference | editor / reference | shadertoy / reference |\n");
  fprintf(f, "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int i = 0; i < n; i++) {
    if (!ok[i] || !is_reference_mode(rs[i].mode)) continue;
    int seen = 0;
    for (int j = 0; j < i && !seen; j++) seen = ok[j] && is_reference_mode(rs[j].mode) && !strcmp(rs[j].name, rs[i].name);
    if (seen) continue;
    const Result *e = find(rs, ok, n, rs[i].name, "editor", 0), *t = find(rs, ok, n, rs[i].name, "shadertoy", 0), *r = find(rs, ok, n, rs[i].name, "reference", 0);
    fprintf(f, "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", rs[i].name, e ? fmt(0, "%.3f", e->ms) : "-", t ? fmt(1, "%.3f", t->ms) : "-", r ? fmt(2, "%.3f", r->ms) : "-", ratio(3, e, r, 0), ratio(4, t, r, 0),
            e ? fmt(5, "%.0f", e->compile_first_ms) : "-", t ? fmt(6, "%.0f", t->compile_first_ms) : "-", r ? fmt(7, "%.0f", r->compile_first_ms) : "-", ratio(8, e, r, 1), ratio(9, t, r, 1));
  }
}

int main(int argc, char **argv) {
  int frames = 30, wall = 0, rounds = 1;
  const char *table = NULL;
  int first = 1;
  while (first < argc && argv[first][0] == '-') {
    if (!strcmp(argv[first], "-n") && first + 1 < argc) frames = atoi(argv[first + 1]), first += 2;
    else if (!strcmp(argv[first], "-o") && first + 1 < argc) table = argv[first + 1], first += 2;
    else if (!strcmp(argv[first], "-r") && first + 1 < argc) rounds = atoi(argv[first + 1]), first += 2;
    else if (!strcmp(argv[first], "-w")) wall = 1, first += 1;
    else die("usage: sdfbench [-n FRAMES] [-r ROUNDS] [-w] [-o TABLE.md] SCENE.txt...");
  }
  if (first >= argc) die("usage: sdfbench [-n FRAMES] [-r ROUNDS] [-w] [-o TABLE.md] SCENE.txt...");
  if (frames < 1) frames = 1;
  if (rounds < 1) rounds = 1;
  load();
  const char *how = "";
  EGLDisplay dpy = open_display(&how);
  make_context(dpy);
  // -w: glFinish-timed frames even where timer queries exist (llvmpipe's measure only part of a frame).
  int gpu_timer = !wall && glGetQueryObjectui64vEXT_ && has_extension("GL_EXT_disjoint_timer_query");
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  printf("GL_RENDERER: %s\nGL_VENDOR: %s\nGL_VERSION: %s\nEGL: %s %s (%s)\ntimer: %s\n", renderer, glGetString(GL_VENDOR), glGetString(GL_VERSION), eglQueryString_(dpy, EGL_VENDOR),
         eglQueryString_(dpy, EGL_VERSION), how, gpu_timer ? "GL_EXT_disjoint_timer_query" : "glFinish, median");

  int n = argc - first;
  Result *results = calloc((size_t)n, sizeof(Result));
  int *ok = calloc((size_t)n, sizeof(int));
  /* Every file in turn, `rounds` times; each file keeps its best frame time and its best compile. */
  for (int round = 0; round < rounds; round++) {
    for (int i = 0; i < n; i++) {
      Result r;
      if (!run_scene(argv[first + i], frames, gpu_timer, round, &r)) continue;
      printf("%s\t%s\t%s\t%.3f ms\tcompile %.1f ms\tfirst frame %.1f ms\tevals %.1f\n", argv[first + i], r.name, r.mode, r.ms, r.compile_ms, r.first_ms, r.evals_mean);
      fflush(stdout);
      Result *best = &results[i];
      if (!ok[i]) *best = r;
      if (r.ms < best->ms) best->ms = r.ms, best->timed_by_gpu = r.timed_by_gpu;
      if (r.compile_ms < best->compile_ms) best->compile_ms = r.compile_ms;
      if (r.compile_first_ms < best->compile_first_ms) best->compile_first_ms = r.compile_first_ms;
      ok[i] = 1;
    }
  }
  int reference = 0;
  for (int i = 0; i < n; i++) reference |= ok[i] && is_reference_mode(results[i].mode);

  /* One row per preset: frame time in each mode (timing files) and evaluations (count files). */
  FILE *out = table ? fopen(table, "w") : NULL;
  FILE *sinks[2] = {stdout, out};
  for (int k = 0; k < 2; k++) {
    FILE *f = sinks[k];
    if (!f) continue;
    fprintf(f, "GPU: %s (%s; %s; %s). %dx%d, median of %d frames%s.\n\n", renderer, glGetString(GL_VERSION), how, gpu_timer ? "GL timer queries" : "glFinish-timed", n > 0 ? results[0].width : 0,
            n > 0 ? results[0].height : 0, frames, rounds > 1 ? fmt(0, ", best of %.0f rounds", rounds) : "");
    if (reference) {
      fprintf(f, "Compile + first frame: from compileShader to the end of the first frame (glFinish), minus a frame.\n\n");
      reference_table(f, results, ok, n);
      continue;
    }
    fprintf(f, "| preset | paper ms | fast ms | fast / paper | paper evals/px | fast evals/px | shader compile+link ms |\n|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < n; i++) {
      const char *name = results[i].name;
      const Result *p = find(results, ok, n, name, "paper", 0);
      const Result *fa = find(results, ok, n, name, "fast", 0);
      /* one row per preset, at its first file that ran */
      int first = ok[i];
      for (int j = 0; j < i && first; j++)
        if (ok[j] && !strcmp(results[j].name, name)) first = 0;
      if (!first) continue;
      const Result *pc = find(results, ok, n, name, "paper", 1);
      const Result *fc = find(results, ok, n, name, "fast", 1);
      /* paper and fast share one shader (the mode is a uniform): the driver caches the second compile, so the larger is the real one. */
      double compile_ms = results[i].compile_ms;
      if (p && p->compile_ms > compile_ms) compile_ms = p->compile_ms;
      if (fa && fa->compile_ms > compile_ms) compile_ms = fa->compile_ms;
      fprintf(f, "| %s | %s | %s | %s | %s | %s | %.0f |\n", name, p ? fmt(4, "%.3f", p->ms) : "-", fa ? fmt(0, "%.3f", fa->ms) : "-", p && fa && p->ms > 0 ? fmt(1, "%.2f", fa->ms / p->ms) : "-",
              pc ? fmt(2, "%.1f", pc->evals_mean) : "-", fc ? fmt(3, "%.1f", fc->evals_mean) : "-", compile_ms);
    }
  }
  if (out) fclose(out);
  eglTerminate_(dpy);
  return 0;
}
