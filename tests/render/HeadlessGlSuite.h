#pragma once
// A test suite with one headless GL context (surfaceless EGL, no DISPLAY) current for all its tests.

#include "HeadlessGlContext.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace strata::render {

class HeadlessGlSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        unsetenv("DISPLAY"); // headless for real: EGL must not need an X server
        context = new HeadlessGlContext;
        ASSERT_TRUE(context->create()) << context->error();
    }
    static void TearDownTestSuite()
    {
        delete context;
        context = nullptr;
    }
    static inline HeadlessGlContext* context = nullptr;
};

} // namespace strata::render
