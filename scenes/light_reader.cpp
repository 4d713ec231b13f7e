// Reading a scene file's lights from JSON (light_reader.h).
#include "light_reader.h"

#include <cmath>

namespace oitref {

void readLights(JsonReader& r, LightSet& l) {
    l.ambient = r.color("ambient", l.ambient);
    if (std::optional<JsonReader> points = r.find("point")) {
        for (std::size_t i = 0; i < points->size(); ++i) {
            JsonReader p = points->element(i);
            PointLight light;
            light.position = p.at("position").vec<3>();
            light.color = p.color("color", light.color);
            light.intensity = p.number("intensity", light.intensity);
            light.range = p.number("range", light.range);
            if (light.range < 0.0f) p.at("range").fail("expected a range >= 0 (0: unbounded)");
            p.finish();
            l.points.push_back(light);
        }
    }
    if (std::optional<JsonReader> spots = r.find("spot")) {
        for (std::size_t i = 0; i < spots->size(); ++i) {
            JsonReader p = spots->element(i);
            SpotLight light;
            light.position = p.at("position").vec<3>();
            light.direction = p.at("direction").vec<3>();
            if (glm::length(light.direction) == 0.0f) p.at("direction").fail("zero direction");
            light.direction = glm::normalize(light.direction);
            light.color = p.color("color", light.color);
            light.intensity = p.number("intensity", light.intensity);
            light.range = p.number("range", light.range);
            if (light.range < 0.0f) p.at("range").fail("expected a range >= 0 (0: unbounded)");
            const float inner = p.number("inner_deg", 20.0f);
            const float outer = p.number("outer_deg", 30.0f);
            if (!(inner >= 0.0f && inner < outer && outer <= 180.0f))
                p.fail("expected 0 <= inner_deg < outer_deg <= 180");
            light.cosInner = std::cos(glm::radians(inner));
            light.cosOuter = std::cos(glm::radians(outer));
            p.finish();
            l.spots.push_back(light);
        }
    }
    if (std::optional<JsonReader> dirs = r.find("directional")) {
        for (std::size_t i = 0; i < dirs->size(); ++i) {
            JsonReader d = dirs->element(i);
            DirectionalLight light;
            light.direction = d.at("direction").vec<3>();
            if (glm::length(light.direction) == 0.0f) d.at("direction").fail("zero direction");
            light.color = d.color("color", light.color);
            light.intensity = d.number("intensity", light.intensity);
            d.finish();
            l.directionals.push_back(light);
        }
    }
    r.finish();
}

}  // namespace oitref
