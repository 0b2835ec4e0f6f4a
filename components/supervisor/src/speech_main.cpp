// phri-speech: says what phri-supervisor asks (phri/supervisor/speech) with espeak-ng, on the audio
// device or, where there is none, into WAV files; every utterance is published on
// phri/speech/utterance with its time and the VES values that caused it. Urgent requests go first.
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/core/rejections.hpp"
#include "phri/supervisor/process_params.hpp"
#include "phri/supervisor/speech_synth.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <mutex>

namespace {
using namespace phri;
namespace fs = std::filesystem;

class SpeechComponent : public Component {
 public:
  explicit SpeechComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<supervisor::SpeechProcessParams>(ctx.options.config_file)),
        device_(chooseDevice(params_, logger_)),
        wav_dir_(fs::path(ctx.options.config_file).parent_path() / params_.wav_dir),
        synth_(params_.voice, params_.rate_wpm, device_),
        requests_(ctx.participant, "phri/supervisor/speech", 0, [this](const phri::msg::SpeechRequest& r) { onRequest(r); }),
        said_(ctx.participant, "phri/speech/utterance") {
    if (!device_) fs::create_directories(wav_dir_);
  }

  double rateHz() const override { return 20; }
  std::uint32_t rejectedInputs() const override { return rejected_.total() + static_cast<std::uint32_t>(dropped_.load()); }
  std::string healthMessage() const override {
    return std::to_string(spoken_) + " said" + (device_ ? " on the audio device" : " into WAV files") +
           (dropped_.load() ? ", " + std::to_string(dropped_.load()) + " dropped (queue full)" : "");
  }

  Step step() override {
    phri::msg::SpeechRequest r;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.empty()) return Step::Continue;
      // The most urgent first; in arrival order among equals.
      auto best = queue_.begin();
      for (auto it = queue_.begin(); it != queue_.end(); ++it)
        if (it->priority() > best->priority()) best = it;
      r = *best;
      queue_.erase(best);
    }
    const auto samples = synth_.synthesize(r.text().c_str());
    phri::msg::SpeechUtterance u;
    setTimeNow(u.header().stamp());
    u.priority(r.priority()), u.rule(r.rule()), u.text(r.text()), u.cause(r.cause());
    u.requested(r.header().stamp());
    u.duration_s(static_cast<double>(samples.size()) / synth_.sampleRate());
    if (!device_) {
      char seq[16];
      std::snprintf(seq, sizeof seq, "%04u_", static_cast<unsigned>(++spoken_));
      const fs::path file = wav_dir_ / (seq + std::string(r.rule().c_str()) + ".wav");
      supervisor::writeWav(file.string(), samples, synth_.sampleRate());
      u.wav_file(file.string().substr(0, 256));
    } else {
      ++spoken_;
    }
    said_.write(u);
    logger_->info("said \"{}\" ({}, {:.2f} s{}{})", r.text().c_str(), r.rule().c_str(), u.duration_s(),
                  device_ ? "" : ", ", device_ ? "" : u.wav_file().c_str());
    return Step::Continue;
  }

 private:
  static bool chooseDevice(const supervisor::SpeechProcessParams& p, const Logger& log) {
    const bool present = supervisor::audioDevicePresent();
    if (p.output == supervisor::SpeechOutput::Device && !present)
      throw config::Error("output: device: this host has no audio playback device (no /dev/snd/pcm*p); use output: wav or auto");
    const bool device = p.output == supervisor::SpeechOutput::Device || (p.output == supervisor::SpeechOutput::Auto && present);
    if (!device) log->info("no audio device in use: writing WAV files into '{}'", p.wav_dir);
    return device;
  }

  void onRequest(const phri::msg::SpeechRequest& r) {
    const std::string text = r.text().c_str();
    if (text.empty()) return reject("phri/supervisor/speech.text", "empty");
    if (r.priority() > phri::msg::SPEECH_URGENT) return reject("phri/supervisor/speech.priority", "unknown value");
    std::lock_guard<std::mutex> lock(mutex_);
    if (static_cast<int>(queue_.size()) >= params_.max_queue) {
      // Full: the oldest request that is not urgent goes (counted, logged); an urgent one always enters.
      auto victim = queue_.end();
      for (auto it = queue_.begin(); it != queue_.end(); ++it)
        if (it->priority() != phri::msg::SPEECH_URGENT) { victim = it; break; }
      if (victim == queue_.end() && r.priority() != phri::msg::SPEECH_URGENT) {
        ++dropped_;
        logger_->warn("speech queue full: dropped \"{}\" ({} dropped so far)", text, dropped_.load());
        return;
      }
      if (victim != queue_.end()) {
        ++dropped_;
        logger_->warn("speech queue full: dropped \"{}\" ({} dropped so far)", victim->text().c_str(), dropped_.load());
        queue_.erase(victim);
      }
    }
    queue_.push_back(r);
  }
  void reject(const std::string& field, const std::string& why) {
    if (rejected_.count()) logger_->warn("rejected input {}: {} ({} so far)", field, why, rejected_.total());
  }

  Logger logger_;
  supervisor::SpeechProcessParams params_;
  bool device_;
  fs::path wav_dir_;
  supervisor::SpeechSynth synth_;
  std::mutex mutex_;
  std::deque<phri::msg::SpeechRequest> queue_;
  std::atomic<std::uint64_t> dropped_{0};  // the listener thread counts, health reads
  std::uint64_t spoken_ = 0;
  RejectionCounter rejected_;
  phri::dds::Reader<phri::msg::SpeechRequestPubSubType> requests_;
  phri::dds::Writer<phri::msg::SpeechUtterancePubSubType> said_;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "speech",
                            [](phri::ProcessContext& ctx) { return std::make_unique<SpeechComponent>(ctx); });
}
