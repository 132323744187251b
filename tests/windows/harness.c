/* A small FMI 2.0 Co-Simulation master for tests/test_windows.py: it loads one FMU library
 * (a Windows DLL under Wine, or the Linux .so when built with gcc) and runs the calls of a script
 * read from stdin, one call a line, printing every call's status and every value read. The test
 * writes the script (the same one for both platforms) and compares the two outputs.
 *
 * Values cross the script and the output as the 16 hex digits of their IEEE-754 bits, so that
 * nothing is rounded on the way.
 *
 *   load PATH                    the library (LoadLibrary / dlopen) and its fmi2* functions
 *   inst NAME GUID URI           fmi2Instantiate(NAME, fmi2CoSimulation, GUID, URI, callbacks, 0, 0)
 *   inst_null_callbacks NAME GUID URI   the same with a NULL callbacks pointer
 *   setup START                  fmi2SetupExperiment(c, 0, 0, START, 0, 0)
 *   enter | exit | terminate | reset | free
 *   setr VR BITS [VR BITS ...]   fmi2SetReal
 *   seti VR INT [VR INT ...]     fmi2SetInteger
 *   setb VR 0|1 [VR 0|1 ...]     fmi2SetBoolean
 *   setd VR BITS [VR BITS ...]   fmi2SetRealInputDerivatives, order 1
 *   step T H                     fmi2DoStep(c, T, H, fmi2True) (T, H as bits)
 *   getr VR [VR ...]             fmi2GetReal; prints "r BITS BITS ..."
 *   geti VR [VR ...]             fmi2GetInteger; prints "i INT ..."
 *   getb VR [VR ...]             fmi2GetBoolean; prints "b 0|1 ..."
 *   getr_null N                  fmi2GetReal(c, NULL, N, NULL): a NULL array with N > 0
 *   null_step                    fmi2DoStep(NULL, 0, 1e-3, fmi2True): a NULL instance
 *   echo TEXT                    prints TEXT (a marker in the output)
 *
 * Every call prints "s CALL STATUS" (STATUS 0..4, or "null"/"ok" for fmi2Instantiate). Each
 * logged message goes to stderr as "log STATUS CATEGORY: MESSAGE". At the end of the script it
 * prints "end"; an unreadable line stops it with exit status 2.
 */
#define __USE_MINGW_ANSI_STDIO 1
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
static void lib_error(const char *p) { fprintf(stderr, "LoadLibrary(%s) failed: error %lu\n", p, (unsigned long)GetLastError()); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
static void lib_error(const char *p) { fprintf(stderr, "dlopen(%s) failed: %s\n", p, dlerror()); }
#endif

typedef void *fmi2Component;
typedef int fmi2Status;
typedef int fmi2Boolean;
typedef unsigned int fmi2ValueReference;
typedef void (*logger_t)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    logger_t logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *,
                                       const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*setup_t)(fmi2Component, fmi2Boolean, double, double, fmi2Boolean, double);
typedef fmi2Status (*call_t)(fmi2Component);
typedef void (*free_t)(fmi2Component);
typedef fmi2Status (*setr_t)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*seti_t)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef fmi2Status (*getr_t)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*geti_t)(fmi2Component, const fmi2ValueReference *, size_t, int *);
typedef fmi2Status (*setd_t)(fmi2Component, const fmi2ValueReference *, size_t, const int *, const double *);
typedef fmi2Status (*step_t)(fmi2Component, double, double, fmi2Boolean);

static struct {
    instantiate_t instantiate;
    setup_t setup;
    call_t enter, exit_, terminate, reset;
    free_t free_;
    setr_t setr;
    seti_t seti, setb;
    getr_t getr;
    geti_t geti, getb;
    setd_t setd;
    step_t step;
} F;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...) {
    (void)env;
    (void)name;
    /* The layer pre-formats its messages and escapes '%' (README, "The FMI layer"). */
    fprintf(stderr, "log %d %s: %s\n", status, category ? category : "(null)", message ? message : "(null)");
}

static void *alloc_mem(size_t n, size_t size) { return calloc(n, size); }

static double from_bits(const char *s) {
    uint64_t u = strtoull(s, NULL, 16);
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

static void print_bits(double d) {
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    printf(" %016" PRIx64, u);
}

static void *need(lib_t l, const char *name) {
    void *p = lib_sym(l, name);
    if (!p) {
        fprintf(stderr, "the library does not export %s\n", name);
        exit(2);
    }
    return p;
}

#define MAXN 256

int main(void) {
    static char line[65536];
    fmi2Component c = NULL;
    fmi2CallbackFunctions cb = {logger, alloc_mem, free, NULL, NULL};
    lib_t lib = NULL;
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    while (fgets(line, sizeof line, stdin)) {
        char *tok[2 * MAXN + 4];
        int n = 0;
        for (char *t = strtok(line, " \t\r\n"); t && n < 2 * MAXN + 4; t = strtok(NULL, " \t\r\n")) tok[n++] = t;
        if (n == 0) continue;
        const char *cmd = tok[0];
        fmi2ValueReference vr[MAXN];
        double rv[MAXN];
        int iv[MAXN];
        size_t m = 0;
        if (!strcmp(cmd, "load") && n == 2) {
            lib = lib_open(tok[1]);
            if (!lib) {
                lib_error(tok[1]);
                return 2;
            }
            F.instantiate = (instantiate_t)need(lib, "fmi2Instantiate");
            F.setup = (setup_t)need(lib, "fmi2SetupExperiment");
            F.enter = (call_t)need(lib, "fmi2EnterInitializationMode");
            F.exit_ = (call_t)need(lib, "fmi2ExitInitializationMode");
            F.terminate = (call_t)need(lib, "fmi2Terminate");
            F.reset = (call_t)need(lib, "fmi2Reset");
            F.free_ = (free_t)need(lib, "fmi2FreeInstance");
            F.setr = (setr_t)need(lib, "fmi2SetReal");
            F.seti = (seti_t)need(lib, "fmi2SetInteger");
            F.setb = (seti_t)need(lib, "fmi2SetBoolean");
            F.getr = (getr_t)need(lib, "fmi2GetReal");
            F.geti = (geti_t)need(lib, "fmi2GetInteger");
            F.getb = (geti_t)need(lib, "fmi2GetBoolean");
            F.setd = (setd_t)need(lib, "fmi2SetRealInputDerivatives");
            F.step = (step_t)need(lib, "fmi2DoStep");
            printf("s load ok\n");
        } else if (!lib) {
            fprintf(stderr, "'%s' before load\n", cmd);
            return 2;
        } else if ((!strcmp(cmd, "inst") || !strcmp(cmd, "inst_null_callbacks")) && n == 4) {
            c = F.instantiate(tok[1], 1 /* fmi2CoSimulation */, tok[2], tok[3],
                              strcmp(cmd, "inst") ? NULL : &cb, 0, 0);
            printf("s %s %s\n", cmd, c ? "ok" : "null");
        } else if (!strcmp(cmd, "setup") && n == 2) {
            printf("s setup %d\n", F.setup(c, 0, 0.0, from_bits(tok[1]), 0, 0.0));
        } else if (!strcmp(cmd, "enter") && n == 1) {
            printf("s enter %d\n", F.enter(c));
        } else if (!strcmp(cmd, "exit") && n == 1) {
            printf("s exit %d\n", F.exit_(c));
        } else if (!strcmp(cmd, "terminate") && n == 1) {
            printf("s terminate %d\n", F.terminate(c));
        } else if (!strcmp(cmd, "reset") && n == 1) {
            printf("s reset %d\n", F.reset(c));
        } else if (!strcmp(cmd, "free") && n == 1) {
            F.free_(c);
            c = NULL;
            printf("s free ok\n");
        } else if ((!strcmp(cmd, "setr") || !strcmp(cmd, "setd") || !strcmp(cmd, "seti") || !strcmp(cmd, "setb")) &&
                   n >= 3 && n % 2 == 1) {
            int ones[MAXN];
            for (int k = 1; k + 1 < n; k += 2, m++) {
                vr[m] = (fmi2ValueReference)strtoul(tok[k], NULL, 10);
                if (cmd[3] == 'r' || cmd[3] == 'd')
                    rv[m] = from_bits(tok[k + 1]);
                else
                    iv[m] = atoi(tok[k + 1]);
                ones[m] = 1;
            }
            fmi2Status s = cmd[3] == 'r'   ? F.setr(c, vr, m, rv)
                           : cmd[3] == 'd' ? F.setd(c, vr, m, ones, rv)
                           : cmd[3] == 'i' ? F.seti(c, vr, m, iv)
                                           : F.setb(c, vr, m, iv);
            printf("s %s %d\n", cmd, s);
        } else if (!strcmp(cmd, "step") && n == 3) {
            printf("s step %d\n", F.step(c, from_bits(tok[1]), from_bits(tok[2]), 1));
        } else if ((!strcmp(cmd, "getr") || !strcmp(cmd, "geti") || !strcmp(cmd, "getb")) && n >= 2 && n <= MAXN + 1) {
            for (int k = 1; k < n; k++) vr[m++] = (fmi2ValueReference)strtoul(tok[k], NULL, 10);
            fmi2Status s = cmd[3] == 'r' ? F.getr(c, vr, m, rv) : cmd[3] == 'i' ? F.geti(c, vr, m, iv) : F.getb(c, vr, m, iv);
            printf("s %s %d\n", cmd, s);
            if (s <= 1) {
                printf("%c", cmd[3]);
                for (size_t k = 0; k < m; k++) {
                    if (cmd[3] == 'r')
                        print_bits(rv[k]);
                    else
                        printf(" %d", iv[k]);
                }
                printf("\n");
            }
        } else if (!strcmp(cmd, "getr_null") && n == 2) {
            printf("s getr_null %d\n", F.getr(c, NULL, (size_t)atoi(tok[1]), NULL));
        } else if (!strcmp(cmd, "null_step") && n == 1) {
            printf("s null_step %d\n", F.step(NULL, 0.0, 1e-3, 1));
        } else if (!strcmp(cmd, "echo")) {
            printf("echo");
            for (int k = 1; k < n; k++) printf(" %s", tok[k]);
            printf("\n");
        } else {
            fprintf(stderr, "unreadable script line: %s (%d words)\n", cmd, n);
            return 2;
        }
        fflush(stdout);
    }
    printf("end\n");
    return 0;
}
