#pragma once
// Which controller closes the loop: the paper's fault-tolerant controller (observers on) or the
// baseline (the same law without the observers, section V.C). Its name is config's ToString.

namespace hgv::bench {

enum class ControllerKind { kProposed, kBaseline };

}  // namespace hgv::bench
