// The dS game's background picture from a file (RELHELL_DS_TEXTURE or view.ds_texture_file),
// read through libpng.
#include "ds_texture.h"

#include <cstdlib>
#include <memory>

#include "ds/game.h"
#include "png.h"

namespace platform {

bool with_ds_texture(shell::game_factory& games, const shell::settings& s, std::string& error)
{
    const char* variable = std::getenv("RELHELL_DS_TEXTURE");
    std::string origin = "RELHELL_DS_TEXTURE", path = variable ? variable : "";
    if (path.empty() && s.find("view.ds_texture_file")) {
        origin = "view.ds_texture_file";
        path = std::string(s.path("view.ds_texture_file"));
    }
    if (path.empty()) return true;
    render::canvas picture;
    std::string why;
    if (!read_png(path, picture, why)) {
        error = origin + ": " + why;
        return false;
    }
    if (picture.width() < 2 || picture.height() < 2) {
        error = origin + ": " + path + ": the picture is smaller than 2x2";
        return false;
    }
    auto image = std::make_shared<const ds::texture_image>(ds::image_from(picture.view()));
    games = [inner = games, image](std::string_view id) {
        std::unique_ptr<shell::game> g = inner(id);
        if (auto* d = dynamic_cast<ds::game*>(g.get())) d->set_texture_image(image);
        return g;
    };
    return true;
}

}  // namespace platform
