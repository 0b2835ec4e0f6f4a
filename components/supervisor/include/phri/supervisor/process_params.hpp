// phri-supervisor's and phri-speech's config files (one field list each: the process reads it,
// `phri run` writes it, `phri params` documents it).
#pragma once

#include "phri/supervisor/speech_params.hpp"

#include <cstdint>
#include <string>

namespace phri::supervisor {

struct SupervisorParams {
  double rate_hz = 50;
  double ves_timeout_s = 0.2;  // an older VES state is no reading: the rules say nothing and start again
  double input_timeout_s = 0.5;   // tasks: an older arm status, track or gripper state is missing
  double target_timeout_s = 0.3;
  std::uint32_t zero_bias_samples = 50;  // joint_transportation: the wrist sensor's bias re-zeroed over this many samples  // timeout_s of phri/arm/target and phri/arm/hand_twist: a silent supervisor brings the arm to rest
  SpeechRuleParams speech;
  PhraseBook phrases;          // the wording; or from phrases_file (relative to this file), which wins
  std::string phrases_file;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

enum class SpeechOutput { Auto, Device, Wav };
constexpr auto enumNames(SpeechOutput) {
  using N = config::EnumName<SpeechOutput>;
  return std::array{N{"auto", SpeechOutput::Auto}, N{"device", SpeechOutput::Device}, N{"wav", SpeechOutput::Wav}};
}

struct SpeechProcessParams {
  std::string voice = "en";
  int rate_wpm = 150;
  SpeechOutput output = SpeechOutput::Auto;  // auto: the audio device when there is one, else WAV files
  std::string wav_dir = "speech";            // relative to this file
  int max_queue = 16;                        // more waiting requests: the oldest non-urgent one is dropped, counted
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

}  // namespace phri::supervisor
