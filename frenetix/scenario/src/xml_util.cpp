#include "xml_util.hpp"

#include <charconv>
#include <cmath>
#include <vector>

namespace frenetix::scenario::detail {

using tinyxml2::XMLElement;

std::string XmlContext::path_of(const XMLElement* e) {
    std::vector<std::string> parts;
    for (const XMLElement* cur = e; cur != nullptr;
         cur = cur->Parent() ? cur->Parent()->ToElement() : nullptr) {
        std::string part = cur->Name();
        if (const char* id = cur->Attribute("id")) {
            part += std::string("[id=") + id + "]";
        } else if (const char* pp = cur->Attribute("planningProblem")) {
            part += std::string("[planningProblem=") + pp + "]";  // solution trajectories
        }
        parts.push_back(std::move(part));
    }
    std::string path;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
        if (!path.empty()) {
            path += '/';
        }
        path += *it;
    }
    return path;
}

void XmlContext::fail(const XMLElement* e, const std::string& message) const {
    throw ScenarioError(file_, e ? e->GetLineNum() : 0, e ? path_of(e) : "", message);
}

namespace {
void check_loaded(const std::string& file, tinyxml2::XMLDocument& doc, tinyxml2::XMLError err) {
    if (err == tinyxml2::XML_SUCCESS) {
        return;
    }
    std::string what;
    switch (err) {
        case tinyxml2::XML_ERROR_FILE_NOT_FOUND:
            what = "file not found";
            break;
        case tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED:
            what = "file could not be opened";
            break;
        case tinyxml2::XML_ERROR_FILE_READ_ERROR:
            what = "file could not be read";
            break;
        case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
            what = "the document is empty";
            break;
        default:
            what = std::string("malformed XML: ") + doc.ErrorStr();
            break;
    }
    throw ScenarioError(file, doc.ErrorLineNum(), "", what);
}
}  // namespace

void XmlContext::load_file(tinyxml2::XMLDocument& doc) const {
    check_loaded(file_, doc, doc.LoadFile(file_.c_str()));
}

void XmlContext::load_text(tinyxml2::XMLDocument& doc, std::string_view text) const {
    check_loaded(file_, doc, doc.Parse(text.data(), text.size()));
}

const XMLElement* XmlContext::child(const XMLElement* e, const char* name) const {
    const XMLElement* c = e->FirstChildElement(name);
    if (c == nullptr) {
        fail(e, std::string("missing required element <") + name + ">");
    }
    return c;
}

std::string XmlContext::text(const XMLElement* e) const {
    const char* t = e->GetText();
    if (t == nullptr) {
        fail(e, "expected text content, found none");
    }
    return std::string(trim(t));
}

double XmlContext::real(const XMLElement* e) const {
    const char* t = e->GetText();
    if (t == nullptr) {
        fail(e, "expected a number, found no text");
    }
    auto v = parse_real(t);
    if (!v) {
        fail(e, "expected a finite number, found '" + std::string(trim(t)) + "'");
    }
    return *v;
}

int XmlContext::integer(const XMLElement* e) const {
    const char* t = e->GetText();
    if (t == nullptr) {
        fail(e, "expected an integer, found no text");
    }
    auto v = parse_int(t);
    if (!v) {
        fail(e, "expected an integer, found '" + std::string(trim(t)) + "'");
    }
    return *v;
}

bool XmlContext::boolean(const XMLElement* e) const {
    const std::string t = text(e);
    if (t == "true" || t == "1") {
        return true;
    }
    if (t == "false" || t == "0") {
        return false;
    }
    fail(e, "expected true or false, found '" + t + "'");
}

std::string XmlContext::attribute(const XMLElement* e, const char* name) const {
    const char* a = e->Attribute(name);
    if (a == nullptr) {
        fail(e, std::string("missing required attribute '") + name + "'");
    }
    return a;
}

std::optional<std::string> XmlContext::opt_attribute(const XMLElement* e, const char* name) {
    const char* a = e->Attribute(name);
    return a ? std::optional<std::string>(a) : std::nullopt;
}

double XmlContext::real_attribute(const XMLElement* e, const char* name) const {
    const std::string a = attribute(e, name);
    auto v = parse_real(a);
    if (!v) {
        fail(e, std::string("attribute '") + name + "' must be a finite number, found '" + a + "'");
    }
    return *v;
}

int XmlContext::int_attribute(const XMLElement* e, const char* name) const {
    const std::string a = attribute(e, name);
    auto v = parse_int(a);
    if (!v) {
        fail(e, std::string("attribute '") + name + "' must be an integer, found '" + a + "'");
    }
    return *v;
}

Vec2 XmlContext::point(const XMLElement* e) const {
    return {real_child(e, "x"), real_child(e, "y")};
}

}  // namespace frenetix::scenario::detail
