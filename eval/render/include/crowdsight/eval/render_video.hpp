// Recording an episode as a video and/or PNG frames (`crowdsight run --video --frames`).
#pragma once

#include <crowdsight/eval/render_frame.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct RecordDef {
  std::string out_dir;  ///< directory the outputs go to (must exist)
  bool video = false;   ///< DIR/episode.mp4 (H.264, fourcc avc1); falls back to DIR/episode.avi (MJPG)
  bool frames = false;  ///< DIR/frames/frame_NNNNNN.png, one per recorded frame
  double fps = 0.0;     ///< video frame rate, 1/s; 0 = the LiDAR rate (real time)
  int stride = 1;       ///< record every stride-th frame (trails still follow every frame)
  RenderDef render;     ///< (render.cost_min is taken from predictor)
  predictor::PredictorDef predictor;  ///< parameters of the recorder's own Predictor (add(frame))
};

/// Renders the frames it is given and writes them out. Owns a Predictor for callers that do not run one.
/// Frames are buffered and drawn (and PNG-encoded) in parallel with TBB, from renderer copies taken in
/// time order, then written in order: the outputs are byte-identical to drawing them one by one.
class EpisodeRecorder {
 public:
  EpisodeRecorder(const sim::Scenario& scenario, std::vector<sim::Obstacle> obstacles, RecordDef def);
  /// Without finish() (an exception, an error) the video is discarded: it is written to a temporary
  /// that only finish() renames to DIR/episode.mp4. Frames already written stay (each one whole).
  ~EpisodeRecorder();
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  /// Record a frame with the caller's predictions (diagnostics may be null).
  void add(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
           const predictor::FrameDiagnostics* diagnostics = nullptr);
  /// Record a frame, running the recorder's own Predictor (RecordDef::predictor) on it first.
  void add(const sim::Frame& frame);

  /// Draw and write the buffered frames now (add() does it every few frames; finish() at the end).
  void flush();
  /// Draw `overlay` (render_frame.hpp) into the next frame added (then forget it).
  void set_nav_overlay(NavOverlay overlay);

  /// Write the buffered frames and close the video (renamed into place). Idempotent. Throws
  /// std::runtime_error if a frame could not be written.
  void finish();

  const std::string& video_path() const;  ///< "" when no video was asked for
  const std::string& message() const;     ///< e.g. the avc1 -> MJPG fallback note; "" if none
  int frames_recorded() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crowdsight::eval
