// samples/tdflutter/render_plugin.cpp — libtdflutter_render.so: the command line's pictures in a
// module of their own, so that `tdflutter` links neither OpenCV nor OSMesa and loads them only
// when it draws (render/include/tdflutter/render/plugin.hpp says why and how it is found).

#include <tdflutter/render/plugin.hpp>
#include <tdflutter/render/study_pictures.hpp>
#include <tdflutter/render/wheel_pictures.hpp>

namespace {

using namespace tdflutter;

const render::plugin table{
    render::plugin_abi{},
    [](const std::filesystem::path& dir, const study::analysis_case& c, const study::flutter_result& r, std::size_t given) {
      render::write_analysis_plots(dir, c, r, given);
    },
    [](const std::filesystem::path& dir, const study::analysis_case& c, const study::picture_settings& p,
       const std::vector<render::cascade_frame>& frames, double v_star, const std::string& title) {
      return render::write_animation(dir, c, p, frames, v_star, title);
    },
    [](const std::filesystem::path& dir, const std::string& name, const study::wheel_response_result& r) {
      render::write_wheel_plots(dir, name, r);
    },
    [](const std::filesystem::path& out, const std::string& stem, const std::vector<render::cascade_frame>& frames,
       const study::picture_settings& p, double gap, const std::string& field, const std::string& title) {
      return render::write_frames(out, stem, frames, p, gap, field, title);
    },
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const tdflutter::render::plugin* tdflutter_render_plugin() { return &table; }
