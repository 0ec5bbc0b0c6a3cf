#pragma once
// Exact sums of double products, as floating-point expansions: the arithmetic under the exact
// orientation predicates (ExactPredicates.cpp).
//
// An expansion represents a number as the exact, unrounded sum of a few doubles. Ours keep
// their components nonoverlapping (the lowest set bit of each lies above the highest set bit
// of the one before) and ordered by increasing magnitude, zeros dropped: then the last
// component alone outweighs all the others together, so its sign is the sign of the sum. The
// method is the one of Shewchuk, "Adaptive precision floating-point arithmetic and fast robust
// geometric predicates" (1997): an exact sum of two doubles (twoSum), an exact product
// (twoProduct, through a fused multiply-add), and growing an expansion by one double at a time.
//
// Exactness needs round-to-nearest double arithmetic without contraction of a * b + c into a
// fused multiply-add behind our back (the build uses ISO C++, where GCC and Clang keep the
// two roundings), and no overflow or underflow: the predicates' callers guarantee that by
// their inputs' range (float coordinates).

#include <array>
#include <cmath>
#include <cstddef>

namespace weft::exact {

// s + e == a + b exactly, with s the rounded sum.
struct SumWithError {
    double sum;
    double error;
};

inline SumWithError twoSum(double a, double b) {
    const double sum = a + b;
    const double bPart = sum - a;
    const double aPart = sum - bPart;
    return {sum, (a - aPart) + (b - bPart)};
}

// p + e == a * b exactly, with p the rounded product: the fused multiply-add computes
// a * b - p with a single rounding, and that difference is itself a double.
inline SumWithError twoProduct(double a, double b) {
    const double product = a * b;
    return {product, std::fma(a, b, -product)};
}

// An expansion of at most Capacity components; each add() may lengthen it by one.
template <std::size_t Capacity>
class Expansion {
public:
    // Adds one double exactly (Shewchuk's Grow-Expansion with zero elimination): the new
    // value runs up through the components, each step leaving behind the rounding error of
    // one exact sum, and ends as the new largest component.
    void add(double value) {
        double carry = value;
        std::size_t kept = 0;
        for (std::size_t k = 0; k < size_; ++k) {
            const SumWithError s = twoSum(carry, components_[k]);
            carry = s.sum;
            if (s.error != 0) components_[kept++] = s.error;  // kept <= k: never overwrites ahead
        }
        if (carry != 0) components_[kept++] = carry;
        size_ = kept;
    }

    // Adds a * b exactly (both parts of the exact product).
    void addProduct(double a, double b) {
        const SumWithError p = twoProduct(a, b);
        add(p.error);
        add(p.sum);
    }

    // -1, 0 or 1: the sign of the exact sum.
    int sign() const {
        if (size_ == 0) return 0;
        return components_[size_ - 1] > 0 ? 1 : -1;
    }

private:
    std::array<double, Capacity> components_{};
    std::size_t size_ = 0;
};

}  // namespace weft::exact
