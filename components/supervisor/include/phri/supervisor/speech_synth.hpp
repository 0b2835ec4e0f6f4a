// Speech synthesis with espeak-ng: text -> 16-bit mono samples, and WAV files for hosts without an
// audio device. Not real-time: phri-speech calls it from its own loop.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phri::supervisor {

// Whether the host has an audio playback device (an ALSA PCM playback node).
bool audioDevicePresent(const std::string& dev_dir = "/dev/snd");

class SpeechSynth {
 public:
  // playback: speak on the audio device as well (synchronously); otherwise samples only.
  // Throws std::runtime_error naming what failed (the voice, espeak-ng's data).
  SpeechSynth(const std::string& voice, int rate_wpm, bool playback);
  ~SpeechSynth();
  SpeechSynth(const SpeechSynth&) = delete;
  SpeechSynth& operator=(const SpeechSynth&) = delete;
  std::vector<std::int16_t> synthesize(const std::string& text);
  int sampleRate() const { return rate_; }

 private:
  int rate_ = 0;
};

// A RIFF/WAVE file, PCM 16-bit mono, written atomically.
void writeWav(const std::string& path, const std::vector<std::int16_t>& samples, int sample_rate);

}  // namespace phri::supervisor
