#pragma once
// The derivatives of the forces, df/dx and df/dv, for implicit integrators.
//
// An implicit integrator clears a ForceJacobian and asks every force to add its derivatives
// at the cloth's current state (Force::addJacobians). Both matrices are sparse, made of 3 x 3
// blocks, and a force adds them in one of two forms:
//  - a pair (i, j, K, D) for a force that depends on x_j - x_i and v_j - v_i only and acts
//    as f on i and -f on j (a spring). K = df_i/dx_j and D = df_i/dv_j stand for the four
//    blocks df_i/dx_i = -K, df_i/dx_j = K, df_j/dx_i = K, df_j/dx_j = -K (and the same for D);
//  - a particle block (p, K, D) for a force on p alone that depends on p's own state:
//    K = df_p/dx_p, D = df_p/dv_p (air drag: D = -c I).
// Forces without derivatives are treated as constant over the step.

#include <weft/Types.h>

#include <vector>

namespace weft {

struct ForceJacobian {
    struct Pair {
        Index i, j;
        Mat3 dfdx;  // df_i / dx_j
        Mat3 dfdv;  // df_i / dv_j
    };
    struct Block {
        Index p;
        Mat3 dfdx;  // df_p / dx_p
        Mat3 dfdv;  // df_p / dv_p
    };

    std::vector<Pair> pairs;
    std::vector<Block> blocks;

    // Set by the integrator: true asks forces for derivatives that keep -df/dx positive
    // semi-definite, for solvers that need a definite system (conjugate gradients). A
    // spring then leaves out its transverse term k (1 - L0 / l)(I - d d^T) while it is
    // compressed (l < L0), where that term would be negative (Baraff and Witkin 1998).
    bool definite = true;

    void clear() {
        pairs.clear();
        blocks.clear();
    }
};

}  // namespace weft
