// The four largest of a stream of cone cosines (kConeBlockedCos until four are in): the 3rd and 4th are the cones
// that hold a group of 3 (limited) and 4 (full) satellites.
#pragma once

namespace sepnav {

struct FourLargest {
    float v[4];  // descending
    explicit FourLargest(float floor_value) : v{floor_value, floor_value, floor_value, floor_value} {}
    void push(float x)
    {
        if (x <= v[3]) return;
        int i = 3;
        while (i > 0 && v[i - 1] < x) {
            v[i] = v[i - 1];
            --i;
        }
        v[i] = x;
    }
};

}  // namespace sepnav
