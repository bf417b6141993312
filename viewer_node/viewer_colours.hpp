// The colours of the viewer (RGB 0..1), shared by the renderer and the pixel tests.
// Seed section 3: wind arrow blue, speed blue, density beige, gaps grey, "now" yellow, thrust
// red, gun voltage violet; section 4: the violet scale box.
#pragma once

namespace ves::viewer::colours {

struct Rgb {
  float r, g, b;
};

inline constexpr Rgb kBackground{0.0f, 0.0f, 0.0f};
inline constexpr Rgb kTether{0.85f, 0.85f, 0.85f};       // main tethers
inline constexpr Rgb kAuxTether{0.30f, 0.80f, 1.00f};    // auxiliary tethers (cyan)
inline constexpr Rgb kExtraTether{0.60f, 0.90f, 0.30f};  // extra tethers (yellow-green)
inline constexpr Rgb kRemoteUnit{1.00f, 0.55f, 0.05f};   // Remote Units (orange)
inline constexpr Rgb kSpacecraft{1.00f, 1.00f, 0.70f};
inline constexpr Rgb kWindArrow{0.15f, 0.35f, 1.00f};   // blue arrow: solar wind direction
inline constexpr Rgb kScaleBox{0.60f, 0.30f, 0.95f};    // violet (-1 km,-1 km)..(+1 km,+1 km)
inline constexpr Rgb kSpeed{0.30f, 0.50f, 1.00f};       // solar wind speed (blue)
inline constexpr Rgb kDensity{0.96f, 0.87f, 0.70f};     // plasma density (beige)
inline constexpr Rgb kGap{0.33f, 0.33f, 0.33f};         // filled data gaps (grey)
inline constexpr Rgb kNow{1.00f, 1.00f, 0.00f};         // the "now" line (yellow)
inline constexpr Rgb kThrust{1.00f, 0.15f, 0.15f};      // thrust history (red)
inline constexpr Rgb kGunVoltage{0.75f, 0.35f, 1.00f};  // gun voltage history (violet)
inline constexpr Rgb kPotdrop{0.30f, 1.00f, 0.40f};     // potdrop spokes (green)
inline constexpr Rgb kPotdropNegative{1.00f, 0.30f, 0.30f};
inline constexpr Rgb kPanelBackground{0.07f, 0.07f, 0.10f};
inline constexpr Rgb kPanelBorder{0.45f, 0.45f, 0.50f};
inline constexpr Rgb kText{0.92f, 0.92f, 0.92f};
inline constexpr Rgb kInfoText{0.70f, 1.00f, 0.70f};
inline constexpr Rgb kMessageText{1.00f, 0.85f, 0.45f};
inline constexpr Rgb kStatusLost{0.60f, 0.00f, 0.00f};  // box behind "Simulation lost"
inline constexpr Rgb kStatusWarn{0.55f, 0.30f, 0.00f};  // box behind bad-input / waiting
inline constexpr Rgb kHelpBox{0.05f, 0.10f, 0.25f};     // help text box
inline constexpr float kHelpDimAlpha = 0.6f;  // black over everything while the help shows

}  // namespace ves::viewer::colours
