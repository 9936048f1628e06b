#include <crowdsight/eval/render_video.hpp>
#include <crowdsight/sim/atomic_file.hpp>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace crowdsight::eval {

namespace {
RecordDef with_cost_scale(RecordDef d) {
  d.render.cost_min = d.predictor.cost_min;
  return d;
}
}  // namespace

struct EpisodeRecorder::Impl {
  /// A recorded frame waiting to be drawn, with the renderer as it was just before it.
  struct Pending {
    sim::Frame frame;
    std::vector<predictor::Prediction> predictions;
    std::optional<predictor::FrameDiagnostics> diagnostics;
    FrameRenderer renderer;
    Image image;
    std::optional<NavOverlay> nav;  ///< the robot's path, chosen rollout and costmap layer (issue 12)
  };
  RecordDef def;
  std::optional<NavOverlay> nav;
  FrameRenderer renderer;
  predictor::Predictor predictor;
  cv::VideoWriter writer;
  std::optional<sim::TemporaryPath> video_tmp;  ///< the video is written here, renamed by finish()
  bool writer_tried = false;
  bool finished = false;
  std::string video_path, message;
  double fps = 10.0;
  int seen = 0, recorded = 0;
  std::vector<Pending> pending;
  std::size_t batch = 8;  ///< frames drawn per parallel round (bounds memory: ~6 MB per 1080p frame)

  Impl(const sim::Scenario& s, std::vector<sim::Obstacle> obstacles, RecordDef d)
      : def(with_cost_scale(std::move(d))),
        renderer(s, std::move(obstacles), def.render),
        predictor(def.predictor) {
    fps = def.fps > 0 ? def.fps : s.lidar.rate_hz / std::max(1, def.stride);
    if (def.frames) {
      std::filesystem::create_directories(std::filesystem::path(def.out_dir) / "frames");
      remove_old_frames();
    }
    batch = static_cast<std::size_t>(std::clamp(2 * tbb::info::default_concurrency(), 2, 32));
  }

  void open_writer(int w, int h) {
    writer_tried = true;
    const auto dir = std::filesystem::path(def.out_dir);
    const std::string mp4 = (dir / "episode.mp4").string();
    video_tmp.emplace(mp4);
    // Silence FFmpeg's own complaints while probing: we report the outcome ourselves.
    writer.open(video_tmp->path(), cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, cv::Size(w, h), true);
    if (writer.isOpened()) {
      video_path = mp4;
      return;
    }
    const std::string avi = (dir / "episode.avi").string();
    video_tmp.emplace(avi);  // removes the failed .mp4 temporary
    writer.open(video_tmp->path(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(w, h), true);
    if (!writer.isOpened()) {
      video_tmp.reset();
      throw std::runtime_error("cannot open a video writer for " + mp4 + " or " + avi);
    }
    video_path = avi;
    message = "H.264 (avc1) encoder unavailable in OpenCV's video backend; wrote MJPG " + avi + " instead";
  }

  /// frame_*.png files an earlier run left in DIR/frames: removed before this run writes its own, so
  /// the directory never mixes two episodes.
  void remove_old_frames() {
    const auto frames_dir = std::filesystem::path(def.out_dir) / "frames";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(frames_dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && e.path().extension() == ".png")
        std::filesystem::remove(e.path(), ec);
    }
  }
};

EpisodeRecorder::EpisodeRecorder(const sim::Scenario& scenario, std::vector<sim::Obstacle> obstacles,
                                 RecordDef def)
    : impl_(std::make_unique<Impl>(scenario, std::move(obstacles), std::move(def))) {}

EpisodeRecorder::~EpisodeRecorder() {
  if (impl_->writer.isOpened()) impl_->writer.release();  // the temporary goes with video_tmp
}

void EpisodeRecorder::set_nav_overlay(NavOverlay overlay) {
  impl_->nav = std::move(overlay);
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
  std::optional<NavOverlay> nav = std::move(m.nav);
  m.nav.reset();
  if (!record || (!m.def.video && !m.def.frames)) {
    m.renderer.remember(frame);  // what render() would do to the trails
    return;
  }
  Impl::Pending p{
      frame, {predictions.begin(), predictions.end()}, std::nullopt, m.renderer.clone(), {}, std::move(nav)};
  if (diagnostics) p.diagnostics = *diagnostics;
  m.renderer.remember(frame);
  m.pending.push_back(std::move(p));
  if (m.pending.size() >= m.batch) flush();
}

void EpisodeRecorder::flush() {
  Impl& m = *impl_;
  if (m.pending.empty()) return;
  const std::filesystem::path frames_dir = std::filesystem::path(m.def.out_dir) / "frames";
  tbb::parallel_for(std::size_t{0}, m.pending.size(), [&](std::size_t i) {
    auto& p = m.pending[i];
    p.image = p.renderer.render(p.frame, p.predictions, p.diagnostics ? &*p.diagnostics : nullptr,
                                p.nav ? &*p.nav : nullptr);
    if (m.def.frames) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(p.frame.index));
      write_png((frames_dir / name).string(), p.image);
    }
  });
  for (auto& p : m.pending) {
    if (m.def.video) {
      const Image& img = p.image;
      if (!m.writer_tried) m.open_writer(img.width, img.height);
      const cv::Mat mat(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.bgr.data()));
      m.writer.write(mat);
    }
    ++m.recorded;
  }
  m.pending.clear();
}

void EpisodeRecorder::finish() {
  if (impl_->finished) return;
  flush();
  impl_->finished = true;
  if (impl_->writer.isOpened()) impl_->writer.release();
  if (impl_->video_tmp) {
    impl_->video_tmp->commit();
    impl_->video_tmp.reset();
  }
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
