/*
 * Tatra 815: a hand-written C reference loop of the model's equations
 * ("Dynamic load on pavement - numerical analysis"; docs/tatra815.md,
 * "Equations" and "How the right-hand side is computed"), the yardstick of
 * benches/tatra815_c.rs. Not part of the product: only the benchmark and
 * tests/c_reference.rs compile it (with the system C compiler, into a shared
 * library loaded at run time).
 *
 * State y = [r1..r9, r1'..r9'] from static equilibrium; ten springs (four
 * suspension rows, six tyre rows):
 *   e = A^T r - U,  e' = A^T r' - U'  (U' = 0: road inputs held over a step),
 *   s = k o e + c o e',
 *   unilateral tyre: F_j = F_j,static - s_j; if F_j <= 0 then s_j = F_j,static,
 *   M r'' = -A s, M diagonal (its inverse precomputed),
 * integrated by classical RK4 (k1..k4, y += h/6 (k1 + 2(k2 + k3) + k4)).
 * A^T has at most four non-zeros per row: they are written out. The
 * operations are those of src/vehicle/tatra815.rs in the same order, so
 * compiled without floating-point contraction (-ffp-contract=off) the two
 * give bit-identical trajectories (tests/c_reference.rs checks that).
 */
#include <stddef.h>

/* The constants of the right-hand side (filled by the caller from the Rust
 * model's parameters and static loads). */
typedef struct {
    double a, b, c, d, e;  /* geometry [m] */
    double k[10];          /* spring stiffnesses [N/m] */
    double cd[10];         /* damper coefficients [N s/m] */
    double minv[9];        /* diag(M)^-1 [1/kg, 1/(kg m^2)] */
    double fz0[6];         /* static tyre loads [N] */
    int bilateral;         /* 1: linear tyre law (no lift-off) */
} wr_t815;

/* y' = f(y) for the road heights u[6] under the tyres; s[10] the spring
 * forces used in the dynamics. */
static inline void rhs(const wr_t815 *p, const double *u, const double *y, double *dy, double *s) {
    const double a = p->a, b = p->b, c = p->c, hd = p->d, he = p->e;
    const double *x = y, *v = y + 9;
    double e[10], ed[10];
    e[0] = x[0] - a * x[1] - hd * x[2] - x[3];
    e[1] = x[0] - a * x[1] + hd * x[2] - x[4];
    e[2] = x[0] + b * x[1] - he * x[2] - x[5];
    e[3] = x[0] + b * x[1] + he * x[2] - x[7];
    e[4] = x[3];
    e[5] = x[4];
    e[6] = x[5] - c * x[6];
    e[7] = x[5] + c * x[6];
    e[8] = x[7] - c * x[8];
    e[9] = x[7] + c * x[8];
    ed[0] = v[0] - a * v[1] - hd * v[2] - v[3];
    ed[1] = v[0] - a * v[1] + hd * v[2] - v[4];
    ed[2] = v[0] + b * v[1] - he * v[2] - v[5];
    ed[3] = v[0] + b * v[1] + he * v[2] - v[7];
    ed[4] = v[3];
    ed[5] = v[4];
    ed[6] = v[5] - c * v[6];
    ed[7] = v[5] + c * v[6];
    ed[8] = v[7] - c * v[8];
    ed[9] = v[7] + c * v[8];
    for (int j = 0; j < 4; j++) s[j] = p->k[j] * e[j] + p->cd[j] * ed[j];
    for (int t = 0; t < 6; t++) {
        int j = t + 4;
        double sj = p->k[j] * (e[j] - u[t]) + p->cd[j] * ed[j];
        if (!p->bilateral && p->fz0[t] - sj <= 0.0) sj = p->fz0[t];
        s[j] = sj;
    }
    double f[9];
    f[0] = -(s[0] + s[1] + s[2] + s[3]);
    f[1] = a * (s[0] + s[1]) - b * (s[2] + s[3]);
    f[2] = hd * (s[0] - s[1]) + he * (s[2] - s[3]);
    f[3] = s[0] - s[4];
    f[4] = s[1] - s[5];
    f[5] = s[2] - s[6] - s[7];
    f[6] = c * (s[6] - s[7]);
    f[7] = s[3] - s[8] - s[9];
    f[8] = c * (s[8] - s[9]);
    for (int i = 0; i < 9; i++) {
        dy[i] = v[i];
        dy[9 + i] = f[i] * p->minv[i];
    }
}

static inline void rk4(const wr_t815 *p, const double *u, double *y, double h) {
    double k1[18], k2[18], k3[18], k4[18], tmp[18], s[10];
    const double h2 = 0.5 * h;
    rhs(p, u, y, k1, s);
    for (int i = 0; i < 18; i++) tmp[i] = y[i] + h2 * k1[i];
    rhs(p, u, tmp, k2, s);
    for (int i = 0; i < 18; i++) tmp[i] = y[i] + h2 * k2[i];
    rhs(p, u, tmp, k3, s);
    for (int i = 0; i < 18; i++) tmp[i] = y[i] + h * k3[i];
    rhs(p, u, tmp, k4, s);
    const double h6 = h / 6.0;
    for (int i = 0; i < 18; i++) y[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/*
 * n_comm communication steps: step k holds the road heights
 * road[(k % n_road) * 6 .. + 6] over n_sub RK4 steps of dt, then writes the
 * six compressive tyre loads F_j = F_j,static - s_j at the new state to
 * fz[k * 6 .. + 6]. y[18] is advanced in place.
 */
void wr_t815_run(const wr_t815 *p, double *y, const double *road, size_t n_road, size_t n_comm, unsigned n_sub,
                 double dt, double *fz) {
    double dy[18], s[10];
    size_t r = 0;
    for (size_t k = 0; k < n_comm; k++) {
        const double *u = road + 6 * r;
        for (unsigned i = 0; i < n_sub; i++) rk4(p, u, y, dt);
        rhs(p, u, y, dy, s);
        for (int t = 0; t < 6; t++) fz[6 * k + t] = p->fz0[t] - s[t + 4];
        if (++r == n_road) r = 0;
    }
}
