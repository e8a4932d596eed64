#pragma once

// Leaning (docs/estimation.md, "Base face"): a sustained extra contact. On open ground a flop
// presses a fourth end cap for a moment as it lands (up to 0.16 s over the shipped gait); a
// robot propped on an obstacle or on another robot keeps it pressed. So more than three end
// caps pressed counts as leaning once it has lasted `lean_after_s` (about a flop); until then
// it is a flop in progress, and no base face.
namespace icosa::components::sensing::estimation {

class LeanDetector {
 public:
  explicit LeanDetector(double lean_after_s) : lean_after_s_(lean_after_s) {}

  // `touching`: the end caps on the ground now. Returns whether the robot leans.
  bool update(double time_s, int touching) {
    if (touching <= 3) {
      extra_ = false;
      return false;
    }
    if (!extra_) {
      extra_ = true;
      extra_since_s_ = time_s;
    }
    return time_s - extra_since_s_ >= lean_after_s_ - 1e-9;
  }

 private:
  double lean_after_s_;
  bool extra_ = false;
  double extra_since_s_ = 0.0;
};

}  // namespace icosa::components::sensing::estimation
