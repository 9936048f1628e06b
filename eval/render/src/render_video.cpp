#include <crowdsight/eval/render_video.hpp>

#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace crowdsight::eval {

namespace {
RecordDef with_cost_scale(RecordDef d) {
  d.render.cost_min = d.predictor.cost_min;
  return d;
}
}  // namespace

struct EpisodeRecorder::Impl {
  RecordDef def;
  FrameRenderer renderer;
  predictor::Predictor predictor;
  cv::VideoWriter writer;
  bool writer_tried = false;
  bool finished = false;
  std::string video_path, message;
  double fps = 10.0;
  int seen = 0, recorded = 0;

  Impl(const sim::Scenario& s, std::vector<sim::Obstacle> obstacles, RecordDef d)
      : def(with_cost_scale(std::move(d))),
        renderer(s, std::move(obstacles), def.render),
        predictor(def.predictor) {
    fps = def.fps > 0 ? def.fps : s.lidar.rate_hz / std::max(1, def.stride);
    if (def.frames) std::filesystem::create_directories(std::filesystem::path(def.out_dir) / "frames");
  }

  void open_writer(int w, int h) {
    writer_tried = true;
    const auto dir = std::filesystem::path(def.out_dir);
    const std::string mp4 = (dir / "episode.mp4").string();
    // Silence FFmpeg's own complaints while probing: we report the outcome ourselves.
    writer.open(mp4, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(w, h), true);
    if (writer.isOpened()) {
      video_path = mp4;
      return;
    }
    std::error_code ec;
    std::filesystem::remove(mp4, ec);
    const std::string avi = (dir / "episode.avi").string();
    writer.open(avi, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(w, h), true);
    if (!writer.isOpened()) throw std::runtime_error("cannot open a video writer for " + mp4 + " or " + avi);
    video_path = avi;
    message = "H.264 (avc1) encoder unavailable in OpenCV's video backend; wrote MJPG " + avi + " instead";
  }
};

EpisodeRecorder::EpisodeRecorder(const sim::Scenario& scenario, std::vector<sim::Obstacle> obstacles,
                                 RecordDef def)
    : impl_(std::make_unique<Impl>(scenario, std::move(obstacles), std::move(def))) {}

EpisodeRecorder::~EpisodeRecorder() {
  try {
    finish();
  } catch (...) {
  }
}

void EpisodeRecorder::add(const sim::Frame& frame) {
  const auto& preds = impl_->predictor.update(frame.time, frame.robot, frame.tracks, frame.lidar.scan);
  add(frame, preds, &impl_->predictor.diagnostics());
}

void EpisodeRecorder::add(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
                          const predictor::FrameDiagnostics* diagnostics) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("EpisodeRecorder::add after finish()");
  const int stride = std::max(1, m.def.stride);
  const bool record = m.seen++ % stride == 0;
  const Image img = m.renderer.render(frame, predictions, diagnostics);  // always: keeps the trails going
  if (!record || (!m.def.video && !m.def.frames)) return;
  if (m.def.frames) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frame.index));
    write_png((std::filesystem::path(m.def.out_dir) / "frames" / name).string(), img);
  }
  if (m.def.video) {
    if (!m.writer_tried) m.open_writer(img.width, img.height);
    const cv::Mat mat(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.bgr.data()));
    m.writer.write(mat);
  }
  ++m.recorded;
}

void EpisodeRecorder::finish() {
  if (impl_->finished) return;
  impl_->finished = true;
  if (impl_->writer.isOpened()) impl_->writer.release();
}

const std::string& EpisodeRecorder::video_path() const {
  return impl_->video_path;
}
const std::string& EpisodeRecorder::message() const {
  return impl_->message;
}
int EpisodeRecorder::frames_recorded() const {
  return impl_->recorded;
}

}  // namespace crowdsight::eval
