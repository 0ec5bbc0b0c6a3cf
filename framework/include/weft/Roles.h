#pragma once
// Roles: small interfaces a component implements besides its kind (Pinning, SpringSource,
// Drawable, Overlay, AirFlow). A front end or a solver asks a component for a role by its type,
// never by the component's type name, so that a third-party plugin taking the role is
// treated exactly like a standard one.

#include <weft/Component.h>

#include <vector>

namespace weft {

// The component as Role, or null when it does not take that role.
template <class Role>
Role* roleOf(Component& component) {
    return dynamic_cast<Role*>(&component);
}
template <class Role>
const Role* roleOf(const Component& component) {
    return dynamic_cast<const Role*>(&component);
}

// Every component of `components` that takes the role, with the component, in order.
template <class Role>
struct WithRole {
    Component* component;
    Role* role;
};
template <class Role, class Components>
std::vector<WithRole<Role>> withRole(const Components& components) {
    std::vector<WithRole<Role>> found;
    for (const auto& c : components)
        if (Role* role = dynamic_cast<Role*>(&*c)) found.push_back({&*c, role});
    return found;
}

}  // namespace weft
