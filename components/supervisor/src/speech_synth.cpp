#include "phri/supervisor/speech_synth.hpp"

#include "phri/core/atomic_file.hpp"

#include <espeak-ng/speak_lib.h>

#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace phri::supervisor {

bool audioDevicePresent(const std::string& dev_dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dev_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("pcmC", 0) == 0 && !n.empty() && n.back() == 'p') return true;
  }
  return false;
}

namespace {
std::vector<std::int16_t>* g_sink = nullptr;  // espeak-ng's callback has no context of ours
std::mutex g_mutex;                           // espeak-ng is one instance per process
bool g_initialised = false;

int collect(short* wav, int n, espeak_EVENT*) {
  if (wav && n > 0 && g_sink) g_sink->insert(g_sink->end(), wav, wav + n);
  return 0;
}
}  // namespace

SpeechSynth::SpeechSynth(const std::string& voice, int rate_wpm, bool playback) {
  std::lock_guard<std::mutex> lock(g_mutex);
  // espeak-ng is initialised once per process and never terminated: espeak_Terminate() of 1.51
  // waits forever on its own worker thread.
  static int rate = 0;
  static bool with_playback = false;
  if (!g_initialised) {
    rate = espeak_Initialize(playback ? AUDIO_OUTPUT_SYNCH_PLAYBACK : AUDIO_OUTPUT_SYNCHRONOUS, 500, nullptr,
                             espeakINITIALIZE_DONT_EXIT);
    if (rate <= 0) throw std::runtime_error("espeak-ng: cannot initialise (is espeak-ng-data installed?)");
    g_initialised = true;
    with_playback = playback;
    espeak_SetSynthCallback(collect);
  } else if (with_playback != playback) {
    throw std::runtime_error("espeak-ng: already initialised for the other output in this process");
  }
  rate_ = rate;
  if (espeak_SetVoiceByName(voice.c_str()) != EE_OK) throw std::runtime_error("espeak-ng: unknown voice '" + voice + "'");
  espeak_SetParameter(espeakRATE, rate_wpm, 0);
}

SpeechSynth::~SpeechSynth() = default;

std::vector<std::int16_t> SpeechSynth::synthesize(const std::string& text) {
  std::lock_guard<std::mutex> lock(g_mutex);
  std::vector<std::int16_t> out;
  g_sink = &out;
  const espeak_ERROR e = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr);
  espeak_Synchronize();
  g_sink = nullptr;
  if (e != EE_OK) throw std::runtime_error("espeak-ng: synthesis failed for '" + text + "'");
  return out;
}

void writeWav(const std::string& path, const std::vector<std::int16_t>& s, int rate) {
  const auto u32 = [](std::string& b, std::uint32_t v) { for (int i = 0; i < 4; ++i) b += static_cast<char>((v >> (8 * i)) & 0xFF); };
  const auto u16 = [](std::string& b, std::uint16_t v) { b += static_cast<char>(v & 0xFF), b += static_cast<char>(v >> 8); };
  const std::uint32_t data = static_cast<std::uint32_t>(s.size() * 2);
  std::string b = "RIFF";
  u32(b, 36 + data);
  b += "WAVEfmt ";
  u32(b, 16), u16(b, 1), u16(b, 1), u32(b, static_cast<std::uint32_t>(rate)), u32(b, static_cast<std::uint32_t>(rate * 2));
  u16(b, 2), u16(b, 16);
  b += "data";
  u32(b, data);
  const std::size_t head = b.size();
  b.resize(head + data);
  std::memcpy(b.data() + head, s.data(), data);  // little-endian host (x86-64, arm64)
  writeFileAtomically(path, b);
}

}  // namespace phri::supervisor
