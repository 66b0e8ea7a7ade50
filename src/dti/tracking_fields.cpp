#include "tessera/dti/tracking_fields.hpp"

namespace tessera::dti {

const char* to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::euler: return "euler";
    case Integrator::rk4: return "rk4";
    case Integrator::rkf45: return "rkf45";
  }
  return "?";
}

const char* to_string(TensorInterpolation interpolation) {
  switch (interpolation) {
    case TensorInterpolation::nearest: return "nearest";
    case TensorInterpolation::trilinear: return "trilinear";
    case TensorInterpolation::log_euclidean: return "log_euclidean";
  }
  return "?";
}

const char* to_string(DirectionMode mode) {
  return mode == DirectionMode::tensor_e1 ? "tensor_e1" : "eudx_vector";
}

const char* to_string(FaStopMode mode) {
  return mode == FaStopMode::interpolated_tensor ? "interpolated_tensor" : "trilinear_fa_map";
}

}  // namespace tessera::dti
