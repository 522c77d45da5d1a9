// RELHELL_DS_TEXTURE: a PNG for the dS game's background, read through libpng.
#include "ds_texture.h"

#include <cstdlib>
#include <memory>

#include "ds/game.h"
#include "png.h"

namespace platform {

bool with_ds_texture(shell::game_factory& games, std::string& error)
{
    const char* path = std::getenv("RELHELL_DS_TEXTURE");
    if (!path || !*path) return true;
    render::canvas picture;
    std::string why;
    if (!read_png(path, picture, why)) {
        error = "RELHELL_DS_TEXTURE: " + why;
        return false;
    }
    if (picture.width() < 2 || picture.height() < 2) {
        error = std::string("RELHELL_DS_TEXTURE: ") + path + ": the picture is smaller than 2x2";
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
