#pragma once
// Reading back what the encoder wrote with Debian's own ffprobe / ffmpeg programs: an
// independent decoder, so a test of the file does not trust the code that wrote it.
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "render/Png.h"

namespace rotorsim::test {

// Runs a shell command; its standard output. Throws if it exits non-zero.
inline std::string runCommand(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error("failed (" + std::to_string(status) + "): " + command + "\n" + out);
  return out;
}

// ffprobe's key=value lines of the first video stream (decoding every frame, so
// nb_read_frames counts the frames a player sees) and of the container (duration).
inline std::map<std::string, std::string> probeVideo(const std::string& path) {
  const std::string out = runCommand(std::string(ROTORSIM_FFPROBE) +
                                     " -v error -count_frames -select_streams v:0 -show_entries "
                                     "stream=codec_name,profile,pix_fmt,color_space,color_primaries,color_transfer,"
                                     "color_range,width,height,nb_read_frames,r_frame_rate,avg_frame_rate:format="
                                     "duration,format_name -of default=noprint_wrappers=1 '" +
                                     path + "'");
  std::map<std::string, std::string> keys;
  std::size_t at = 0;
  while (at < out.size()) {
    const std::size_t end = std::min(out.find('\n', at), out.size());
    const std::string line = out.substr(at, end - at);
    if (const std::size_t eq = line.find('='); eq != std::string::npos) keys[line.substr(0, eq)] = line.substr(eq + 1);
    at = end + 1;
  }
  return keys;
}

// Frame k (counted from 0) of a video, decoded by ffmpeg to RGB with the BT.709 matrix and
// limited range the file is tagged with, chroma upsampled bicubically.
inline Image decodeFrame(const std::string& video, int k, const std::string& png) {
  runCommand(std::string(ROTORSIM_FFMPEG) + " -v error -y -i '" + video + "' -vf 'select=eq(n\\," + std::to_string(k) +
             "),scale=in_color_matrix=bt709:in_range=tv:out_range=pc:flags=bicubic+accurate_rnd+full_chroma_int,"
             "format=rgb24' -frames:v 1 '" + png + "'");
  return readPng(png).image;
}

// A PNG through yuv420p (BT.709, limited range) and back with FFmpeg's scaler alone, no
// codec: what chroma subsampling by itself does to a picture.
inline Image chromaRoundTrip420(const std::string& png, const std::string& out) {
  runCommand(std::string(ROTORSIM_FFMPEG) + " -v error -y -i '" + png +
             "' -vf 'scale=out_color_matrix=bt709:out_range=tv:flags=bicubic+accurate_rnd+full_chroma_int,"
             "format=yuv420p,scale=in_color_matrix=bt709:in_range=tv:out_range=pc:flags=bicubic+accurate_rnd+"
             "full_chroma_int,format=rgb24' '" + out + "'");
  return readPng(out).image;
}

}  // namespace rotorsim::test
