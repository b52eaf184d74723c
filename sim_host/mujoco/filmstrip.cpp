#include "sim_host/mujoco/filmstrip.hpp"

#include <GL/osmesa.h>
#include <cairo.h>

#include <cstdint>
#include <memory>

namespace namo::sim_host::mujoco {

namespace {

constexpr int kWidth = 640;        // one frame [px]
constexpr int kHeight = 480;
constexpr int kColumns = 3;
constexpr int kCaption = 28;       // caption band above each frame [px]

// An OSMesa context bound to its own buffer for as long as it lives.
class OffscreenGl {
 public:
  OffscreenGl() : m_buffer(static_cast<std::size_t>(kWidth) * kHeight * 4) {
    m_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (m_ctx != nullptr && !OSMesaMakeCurrent(m_ctx, m_buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
      OSMesaDestroyContext(m_ctx);
      m_ctx = nullptr;
    }
  }
  ~OffscreenGl() {
    if (m_ctx != nullptr) OSMesaDestroyContext(m_ctx);
  }
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;
  [[nodiscard]] bool ok() const { return m_ctx != nullptr; }

 private:
  std::vector<unsigned char> m_buffer;
  OSMesaContext m_ctx = nullptr;
};

// One frame into the strip at (x0, y0): RGB rows bottom-up into cairo's ARGB32.
void blit(const std::vector<unsigned char>& rgb, cairo_surface_t* strip, int x0, int y0) {
  unsigned char* dst = cairo_image_surface_get_data(strip);
  const int stride = cairo_image_surface_get_stride(strip);
  for (int y = 0; y < kHeight; ++y) {
    const unsigned char* src = rgb.data() + static_cast<std::size_t>(kHeight - 1 - y) * kWidth * 3;
    auto* row = reinterpret_cast<std::uint32_t*>(dst + static_cast<std::size_t>(y0 + y) * stride) + x0;
    for (int x = 0; x < kWidth; ++x) {
      row[x] = 0xFF000000u | (static_cast<std::uint32_t>(src[3 * x]) << 16) |
               (static_cast<std::uint32_t>(src[3 * x + 1]) << 8) | src[3 * x + 2];
    }
  }
  cairo_surface_mark_dirty(strip);
}

}  // namespace

void Filmstrip::capture(const mjModel* m, const mjData* d, const std::string& caption) {
  m_frames.push_back({std::vector<double>(d->qpos, d->qpos + m->nq), caption});
}

bool Filmstrip::write(const mjModel* m, const std::string& path, std::string* error) const {
  if (m_frames.empty()) {
    *error = "no frames";
    return false;
  }
  OffscreenGl gl;
  if (!gl.ok()) {
    *error = "no off-screen OpenGL context (OSMesa)";
    return false;
  }
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  mjv_defaultOption(&opt);
  mjv_defaultCamera(&cam);
  mjv_makeScene(m, &scn, 4000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  mjData* d = mj_makeData(m);
  const int count = static_cast<int>(m_frames.size());
  const int columns = count < kColumns ? count : kColumns;
  const int rows = (count + kColumns - 1) / kColumns;
  cairo_surface_t* strip = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, columns * kWidth, rows * (kHeight + kCaption));
  cairo_t* cr = cairo_create(strip);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_surface_flush(strip);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(kWidth) * kHeight * 3);
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "PELVIS_S");
  const mjrRect viewport = {0, 0, kWidth, kHeight};
  for (int k = 0; k < count; ++k) {
    const Frame& f = m_frames[static_cast<std::size_t>(k)];
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = f.qpos[static_cast<std::size_t>(i)];
    mj_forward(m, d);
    cam.type = mjCAMERA_FREE;
    for (int a = 0; a < 3; ++a) cam.lookat[a] = d->xpos[3 * pelvis + a];
    cam.lookat[2] = 0.6;
    cam.distance = 3.4;
    cam.azimuth = 60.0;
    cam.elevation = -32.0;
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(viewport, &scn, &con);
    mjr_readPixels(rgb.data(), nullptr, viewport, &con);
    const int x0 = (k % kColumns) * kWidth;
    const int y0 = (k / kColumns) * (kHeight + kCaption);
    blit(rgb, strip, x0, y0 + kCaption);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 16);
    cairo_move_to(cr, x0 + 8, y0 + 20);
    cairo_show_text(cr, f.caption.c_str());
  }
  mj_deleteData(d);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  cairo_destroy(cr);
  const bool ok = cairo_surface_write_to_png(strip, path.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(strip);
  if (!ok) *error = path + ": cannot write";
  return ok;
}

}  // namespace namo::sim_host::mujoco
