#include "hgv/controller/terminal_sliding_mode.h"

#include "hgv/controller/vector_ops.h"

namespace hgv::control {

TerminalSlidingMode::TerminalSlidingMode(const ControllerGains& g)
    : k1_(g.k1), k2_(g.k2), r1_(g.r1()), r2_(g.r2), eta1_(g.eta1), eta2_(g.eta2), r3_(g.r3) {}

TerminalSlidingMode::Terms TerminalSlidingMode::Evaluate(const Eigen::Vector3d& y1_tilde,
                                                         const Eigen::Vector3d& y2_tilde) const {
  Terms t;
  t.reach = k1_ * Sig(y1_tilde, r1_) + k2_ * Sig(y2_tilde, r2_);
  t.S = y2_tilde + integral_;
  t.v = t.reach + eta1_ * t.S + eta2_ * Sig(t.S, r3_);
  return t;
}

}  // namespace hgv::control
