// Placeholder until the pipeline lands (issue 7): passes nothing through.
#include <crowdsight/predictor/predictor.hpp>

namespace crowdsight::predictor {

struct Predictor::Impl {
  PredictorDef def;
  std::vector<Prediction> predictions;
  FrameDiagnostics diagnostics;
};

Predictor::Predictor(const PredictorDef& def) : impl_(std::make_unique<Impl>()) { impl_->def = def; }
Predictor::~Predictor() = default;
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;
const std::vector<Prediction>& Predictor::update(double, const Pose2&, std::span<const Track>, const Scan&) {
  return impl_->predictions;
}
const std::vector<Prediction>& Predictor::predictions() const { return impl_->predictions; }
const FrameDiagnostics& Predictor::diagnostics() const { return impl_->diagnostics; }
const PredictorDef& Predictor::def() const { return impl_->def; }
void Predictor::reset() { *impl_ = Impl{impl_->def, {}, {}}; }

}  // namespace crowdsight::predictor
