// Deterministic random quaternions and vectors for the identity tests.
#pragma once

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "math/quat.h"

namespace qs::test {

class Rng {
 public:
  explicit Rng(unsigned seed = 12345) : gen_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(gen_); }
  math::Quat quat() { return {uniform(-2, 2), uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)}; }
  // Uniformly distributed unit quaternion (Shoemake's method), computed in double.
  math::Quat unit_quat() {
    const double u1 = std::uniform_real_distribution<double>(0, 1)(gen_);
    const double u2 = std::uniform_real_distribution<double>(0, 2 * M_PI)(gen_);
    const double u3 = std::uniform_real_distribution<double>(0, 2 * M_PI)(gen_);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return {float(a * std::sin(u2)), float(a * std::cos(u2)), float(b * std::sin(u3)),
            float(b * std::cos(u3))};
  }
  glm::vec3 vec() { return {uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)}; }
  std::mt19937& gen() { return gen_; }

 private:
  std::mt19937 gen_;
};

inline ::testing::AssertionResult QuatNear(math::Quat a, math::Quat b, float eps) {
  if (math::near(a, b, eps)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs (" << b.x << ", " << b.y << ", "
         << b.z << ", " << b.w << "), eps " << eps;
}

inline ::testing::AssertionResult VecNear(glm::vec3 a, glm::vec3 b, float eps) {
  if (std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps && std::fabs(a.z - b.z) <= eps)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                       << b.y << ", " << b.z << "), eps " << eps;
}

}  // namespace qs::test
