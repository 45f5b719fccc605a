#include "render/Palette.h"

namespace rotorsim {

Rgba8 seriesColor(int k) {
  constexpr Rgba8 order[7] = {okabeIto::blue, okabeIto::vermillion, okabeIto::bluishGreen, okabeIto::orange,
                              okabeIto::reddishPurple, okabeIto::skyBlue, okabeIto::yellow};
  return order[((k % 7) + 7) % 7];
}

Rgba8 modelColor(const std::string& model) {
  if (model == "two-phase") return okabeIto::blue;
  if (model == "half-sommerfeld") return okabeIto::orange;
  if (model == "elrod") return okabeIto::bluishGreen;
  if (model == "short-bearing") return okabeIto::reddishPurple;
  if (model == "measurement") return okabeIto::black;
  return okabeIto::vermillion;
}

}  // namespace rotorsim
