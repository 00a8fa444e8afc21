#include "replay_faults.hpp"

#include <tinyxml2.h>

namespace frenetix::sim {

std::set<std::string> crashing_vehicles(const std::string& collision_xml,
                                        const std::string& sumo_messages) {
    std::set<std::string> out;
    tinyxml2::XMLDocument doc;
    if (!collision_xml.empty() &&
        doc.Parse(collision_xml.data(), collision_xml.size()) == tinyxml2::XML_SUCCESS &&
        doc.RootElement() != nullptr) {
        for (const auto* c = doc.RootElement()->FirstChildElement("collision"); c;
             c = c->NextSiblingElement("collision")) {
            if (const char* id = c->Attribute("collider"))
                out.insert(id);
        }
    }
    const std::string tag = "Teleporting vehicle '";
    for (auto at = sumo_messages.find(tag); at != std::string::npos;
         at = sumo_messages.find(tag, at + 1)) {
        const auto start = at + tag.size(), end = sumo_messages.find('\'', start);
        if (end != std::string::npos)
            out.insert(sumo_messages.substr(start, end - start));
    }
    return out;
}

}  // namespace frenetix::sim
