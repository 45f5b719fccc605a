#include "render/Figure.h"

#include "render/Png.h"

namespace rotorsim {

int FigureSize::width() const { return widthPx > 0 ? widthPx : pixelsFromMillimetres(widthMm, dpi); }
int FigureSize::height() const { return heightPx > 0 ? heightPx : pixelsFromMillimetres(heightMm, dpi); }

}  // namespace rotorsim
