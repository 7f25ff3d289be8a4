#include "core/Registry.hpp"

#include "core/Dictionary.hpp"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace {

struct Shape {
    static constexpr const char* familyName = "shape";
    using Registry = mps::Registry<Shape, double>;
    virtual ~Shape() = default;
    virtual double area() const = 0;
};

struct Square : Shape {
    explicit Square(double a) : a_(a) {}
    double area() const override { return a_ * a_; }
    double a_;
};

struct Circle : Shape {
    explicit Circle(double r) : r_(r) {}
    double area() const override { return 3.0 * r_ * r_; }
    double r_;
};

mps::RegisterModel<Shape::Registry> squareReg{
    {"square", {"box"}, "a square", [](double a) { return std::make_unique<Square>(a); }}};
mps::RegisterModel<Shape::Registry> circleReg{
    {"circle", {}, "a circle", [](double r) { return std::make_unique<Circle>(r); }}};

} // namespace

TEST(Registry, CreatesByNameAndAlias) {
    const auto& reg = Shape::Registry::instance();
    EXPECT_DOUBLE_EQ(reg.create("square", 2.0)->area(), 4.0);
    EXPECT_DOUBLE_EQ(reg.create("box", 3.0)->area(), 9.0);
    EXPECT_DOUBLE_EQ(reg.create("circle", 1.0)->area(), 3.0);
}

TEST(Registry, UnknownNameListsValidNames) {
    try {
        Shape::Registry::instance().create("triangle", 1.0);
        FAIL() << "expected an error";
    } catch (const mps::Error& e) {
        EXPECT_STREQ(e.what(), "unknown shape 'triangle'\n  valid shapes: circle, square (box)");
    }
}

TEST(Registry, DuplicateRegistrationIsAnError) {
    EXPECT_THROW(Shape::Registry::instance().add(
                     {"circle", {}, "again", [](double r) { return std::make_unique<Circle>(r); }}),
                 mps::Error);
    EXPECT_THROW(
        Shape::Registry::instance().add({"other",
                                         {"box"},
                                         "alias clash",
                                         [](double r) { return std::make_unique<Circle>(r); }}),
        mps::Error);
}

TEST(Registry, DictionarySelectionIsLocated) {
    auto d = mps::Dictionary::fromString("shape: hexagon\nother: box\n", "system/s.yaml");
    try {
        d.select<Shape::Registry>("shape");
        FAIL() << "expected an error";
    } catch (const mps::Error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("system/s.yaml:1:8: key 'shape': unknown shape 'hexagon'"),
                  std::string::npos)
            << msg;
        EXPECT_NE(msg.find("valid shapes: circle, square (box)"), std::string::npos) << msg;
    }
    EXPECT_EQ(d.select<Shape::Registry>("other").name, "square");
    EXPECT_EQ(d.selectOrDefault<Shape::Registry>("absent", "circle").name, "circle");
}
