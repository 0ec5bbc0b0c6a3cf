#include "PairResponse.h"

namespace weft::self_collision {

namespace {

// sum_k weight[k]^2 invMass[k]: how far r moves per unit of lambda.
double generalisedInverseMass(const PairContact& contact) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += contact.weight[k] * contact.weight[k] * contact.inverseMass[k];
    return sum;
}

// Changes r by `delta`, shared among the particles by weight and inverse mass.
bool moveSeparation(const PairContact& contact, const Vec3d& delta, std::vector<Vec3>& x) {
    const double inverseMass = generalisedInverseMass(contact);
    if (!(inverseMass > 0)) return false;
    const Vec3d lambda = delta / inverseMass;
    for (int k = 0; k < 4; ++k) {
        const double share = contact.weight[k] * contact.inverseMass[k];
        if (share != 0) x[contact.particle[k]] += (share * lambda).cast<Real>();
    }
    return true;
}

}  // namespace

double separation(const PairContact& contact, std::span<const Vec3> x) {
    Vec3d r = Vec3d::Zero();
    for (int k = 0; k < 4; ++k) r += contact.weight[k] * x[contact.particle[k]].cast<double>();
    return contact.normal.dot(r);
}

bool pushApart(const PairContact& contact, double depth, std::vector<Vec3>& x) {
    return moveSeparation(contact, depth * contact.normal, x);
}

void applyFriction(const PairContact& contact, double depth, double mu, std::span<const Vec3> start,
                   std::vector<Vec3>& x) {
    if (!(mu > 0) || !(depth > 0)) return;
    Vec3d motion = Vec3d::Zero();
    for (int k = 0; k < 4; ++k) {
        const Index p = contact.particle[k];
        motion += contact.weight[k] * (x[p] - start[p]).cast<double>();
    }
    const Vec3d slip = motion - contact.normal.dot(motion) * contact.normal;
    const double length = slip.norm();
    if (!(length > 0)) return;
    const double limit = mu * depth;
    const Vec3d removed = length <= limit ? slip : Vec3d(slip * (limit / length));
    moveSeparation(contact, -removed, x);
}

}  // namespace weft::self_collision
