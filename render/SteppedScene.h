#pragma once
// A renderer whose scene can be drawn in steps of bounded work, each issued on its own event-loop turn
// (RestFrame.h: the viewport's frame at rest). The renderer's own beginScene() says what a step is and
// begins the steps; renderStep() issues the next; once it returns false the scene is resolved and
// presentScene() may run (in bands of rows, scissored by the caller). GL-free header.

#include "ProjectSettings.h"

namespace strata::render {

class SteppedScene {
public:
    // Issues the next step; false when there was none left.
    virtual bool renderStep() = 0;
    // The view transform of the scene into `framebuffer` (a GL name) at its origin, 1:1.
    virtual void presentScene(unsigned framebuffer, const ColourSettings& colour) = 0;

protected:
    SteppedScene() = default;
    SteppedScene(const SteppedScene&) = default;
    SteppedScene& operator=(const SteppedScene&) = default;
    ~SteppedScene() = default; // never owned through this interface
};

} // namespace strata::render
