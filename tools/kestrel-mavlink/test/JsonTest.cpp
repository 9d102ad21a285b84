// SPDX-License-Identifier: MIT
#include <string>

#include "CppUTest/TestHarness.h"
#include "tools/kestrel-mavlink/Json.hpp"

using namespace kestrel_mavlink;

TEST_GROUP(Json){};

TEST(Json, ParsesNestedValuesAndKeepsNumberText) {
    JsonValue v;
    std::string err;
    CHECK(parseJson(R"( {"a": [1, -2.5e3, "x"], "b": {"c": true, "d": null}, "big": 18446744073709551615} )", v, err));
    LONGS_EQUAL(static_cast<int>(JsonValue::Kind::kObject), static_cast<int>(v.kind));
    const JsonValue* a = v.find("a");
    CHECK(a != nullptr);
    LONGS_EQUAL(3, a->items.size());
    STRCMP_EQUAL("-2.5e3", a->items[1].text.c_str());
    STRCMP_EQUAL("x", a->items[2].text.c_str());
    CHECK(v.find("b")->find("c")->boolean);
    STRCMP_EQUAL("18446744073709551615", v.find("big")->text.c_str());
}

TEST(Json, ErrorsNameTheColumn) {
    JsonValue v;
    std::string err;
    CHECK_FALSE(parseJson(R"({"a": 1,})", v, err));
    CHECK(err.find("column 9") != std::string::npos);
    CHECK_FALSE(parseJson(R"({"a": tru})", v, err));
    CHECK_FALSE(parseJson(R"({"a": 01})", v, err));
    CHECK_FALSE(parseJson(R"({"a": "x)", v, err));
    CHECK(err.find("unterminated") != std::string::npos);
    CHECK_FALSE(parseJson(R"({"a": 1} x)", v, err));
    CHECK_FALSE(parseJson(R"({"a": 1, "a": 2})", v, err));
    CHECK(err.find("duplicate") != std::string::npos);
}

TEST(Json, DeepNestingIsRefusedNotACrash) {
    JsonValue v;
    std::string err;
    CHECK_FALSE(parseJson(std::string(10000, '['), v, err));
    CHECK(err.find("deep") != std::string::npos);
}

TEST(Json, AnyByteStringRoundTrips) {
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<char>(i));
    std::string text;
    appendJsonString(text, bytes);
    JsonValue v;
    std::string err;
    CHECK(parseJson(text, v, err));
    CHECK(v.text == bytes);
}

TEST(Json, UnicodeEscapesAboveByteRangeBecomeUtf8) {
    JsonValue v;
    std::string err;
    CHECK(parseJson(R"("\u00e9\u20ac")", v, err));
    STRCMP_EQUAL("\xe9\xe2\x82\xac", v.text.c_str());
}
