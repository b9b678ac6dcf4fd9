/* Element kernel checks: tangent = central differences of the internal force, force =
   differences of the energy, zero force under rigid motion, mass matrix against Eq. 12. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fem/element.h"
#include "fem/shape.h"
#include "test_macros.h"

static double urand(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffffff) / (double)0xffffff;
}

static void params_for(int variant, ancf_element_params *p)
{
    memset(p, 0, sizeof *p);
    p->form.quad_axial = 5;
    p->form.quad_bending = 3;
    p->EA = 2.07e9;
    p->EI = 1.725e6;
    p->EI4 = 2.07e11 * 0.1 * pow(0.1, 5) / 80.0;
    switch (variant) {
    case 0: p->form.energy = ANCF_ENERGY_DECOUPLED; p->form.axial = ANCF_AXIAL_BIOT; p->form.bending = ANCF_BENDING_MATERIAL; break;
    case 1: p->form.energy = ANCF_ENERGY_DECOUPLED; p->form.axial = ANCF_AXIAL_GREEN; p->form.bending = ANCF_BENDING_GEOMETRIC; break;
    case 2: p->form.energy = ANCF_ENERGY_DECOUPLED; p->form.axial = ANCF_AXIAL_BIOT; p->form.bending = ANCF_BENDING_GEOMETRIC; break;
    case 3: p->form.energy = ANCF_ENERGY_DECOUPLED; p->form.axial = ANCF_AXIAL_GREEN; p->form.bending = ANCF_BENDING_MATERIAL; break;
    default: p->form.energy = ANCF_ENERGY_SVK; p->form.axial = ANCF_AXIAL_GREEN; p->form.bending = ANCF_BENDING_MATERIAL; break;
    }
    ENSURE(ancf_element_params_init(p));
}

/* Reference element: straight (curved = 0) or a circular arc of radius R through angle phi. */
static void reference(int curved, double L, double q0[8])
{
    if (!curved) {
        const double c = 0.6, s = 0.8; /* inclined straight element */
        const double q[8] = {0.1, -0.2, c, s, 0.1 + L * c, -0.2 + L * s, c, s};
        memcpy(q0, q, sizeof q);
        return;
    }
    const double R = 0.7, phi = L / R;
    const double q[8] = {R, 0, 0, 1, R * cos(phi), R * sin(phi), -sin(phi), cos(phi)};
    memcpy(q0, q, sizeof q);
}

int main(void)
{
    unsigned seed = 12345u;
    const double L = 0.5;
    for (int variant = 0; variant < 5; variant++) {
        ancf_element_params p;
        params_for(variant, &p);
        for (int curved = 0; curved < 2; curved++) {
            double q0[8];
            reference(curved, L, q0);
            ancf_element_ref ref;
            ancf_element_ref_init(&p, L, q0, &ref);

            /* stress free in the reference configuration */
            double f[8], K[64];
            const double U0 = ancf_element_internal(&p, &ref, q0, f, K);
            ENSURE_SMALL(U0, 1e-6);
            for (int i = 0; i < 8; i++) ENSURE_SMALL(f[i], 1e-3);

            for (int trial = 0; trial < 20; trial++) {
                /* random large deformation: rotation by up to 180 deg, stretch 0.8..1.2,
                   plus random perturbations of positions and slopes */
                const double ang = (urand(&seed) - 0.5) * 2.0 * 3.14159;
                const double str = 0.8 + 0.4 * urand(&seed);
                double q[8];
                for (int a = 0; a < 4; a++) {
                    const double x = q0[2 * a], y = q0[2 * a + 1];
                    const double sc = (a % 2 == 0) ? str : str;
                    q[2 * a] = sc * (cos(ang) * x - sin(ang) * y) + 0.1 * (urand(&seed) - 0.5);
                    q[2 * a + 1] = sc * (sin(ang) * x + cos(ang) * y) + 0.1 * (urand(&seed) - 0.5);
                }
                ancf_element_internal(&p, &ref, q, f, K);
                double fscale = 0, kscale = 0;
                for (int i = 0; i < 8; i++) fscale = fmax(fscale, fabs(f[i]));
                for (int i = 0; i < 64; i++) kscale = fmax(kscale, fabs(K[i]));
                /* symmetric tangent (it is a Hessian) */
                for (int i = 0; i < 8; i++)
                    for (int j = 0; j < i; j++) ENSURE_SMALL((K[8 * i + j] - K[8 * j + i]) / kscale, 1e-12);
                /* tangent vs central differences of f, relative 1e-6 */
                for (int j = 0; j < 8; j++) {
                    const double h = 1e-6;
                    double qp[8], qm[8], fp[8], fm[8];
                    memcpy(qp, q, sizeof q);
                    memcpy(qm, q, sizeof q);
                    qp[j] += h;
                    qm[j] -= h;
                    const double Up = ancf_element_internal(&p, &ref, qp, fp, NULL);
                    const double Um = ancf_element_internal(&p, &ref, qm, fm, NULL);
                    for (int i = 0; i < 8; i++) ENSURE_SMALL(((fp[i] - fm[i]) / (2 * h) - K[8 * i + j]) / kscale, 1e-6);
                    /* force vs central differences of the energy */
                    ENSURE_SMALL(((Up - Um) / (2 * h) - f[j]) / fscale, 1e-6);
                }
            }

            /* rigid body motion: zero internal force for the decoupled measures (objective);
               SVK is objective too. */
            for (int trial = 0; trial < 5; trial++) {
                const double ang = (urand(&seed) - 0.5) * 6.0;
                const double tx = urand(&seed) * 10 - 5, ty = urand(&seed) * 10 - 5;
                double q[8];
                for (int a = 0; a < 4; a++) {
                    const double x = q0[2 * a], y = q0[2 * a + 1];
                    const int pos = (a % 2 == 0);
                    q[2 * a] = cos(ang) * x - sin(ang) * y + (pos ? tx : 0);
                    q[2 * a + 1] = sin(ang) * x + cos(ang) * y + (pos ? ty : 0);
                }
                const double U = ancf_element_internal(&p, &ref, q, f, NULL);
                ENSURE_SMALL(U, 1e-6);
                for (int i = 0; i < 8; i++) ENSURE_SMALL(f[i], 1e-3);
            }
        }
    }

    /* Mass matrix (Eq. 12): translation kinetic energy = rhoA L v^2 / 2 exactly, and
       M_11 = 13/35 rhoA L (classical Hermite mass). */
    {
        double M[64];
        const double rhoA = 7.85, Le = 0.3;
        ancf_element_mass(rhoA, Le, M);
        const double v[8] = {2, -1, 0, 0, 2, -1, 0, 0};
        double T = 0;
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++) T += 0.5 * v[i] * M[8 * i + j] * v[j];
        ENSURE_CLOSE(T, 0.5 * rhoA * Le * 5.0, 1e-13);
        ENSURE_CLOSE(M[0], 13.0 / 35.0 * rhoA * Le, 1e-14);
        ENSURE_CLOSE(M[8 * 2 + 2], rhoA * Le * Le * Le / 105.0, 1e-14);
    }
    TEST_EXIT();
}
