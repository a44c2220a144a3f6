// Who may use the dashboard: the endpoint, loopback or not, tokens.

#include "web/access.hpp"

#include <gtest/gtest.h>

using namespace hemuro;

TEST(Access, EndpointsParseWithOrWithoutAHost) {
  auto port_only = web::parse_endpoint("8080");
  ASSERT_TRUE(std::holds_alternative<web::Endpoint>(port_only));
  EXPECT_EQ(std::get<web::Endpoint>(port_only).host, "127.0.0.1");
  EXPECT_EQ(std::get<web::Endpoint>(port_only).port, 8080);
  auto any = web::parse_endpoint("0.0.0.0:0");
  ASSERT_TRUE(std::holds_alternative<web::Endpoint>(any));
  EXPECT_EQ(std::get<web::Endpoint>(any).host, "0.0.0.0");
  auto v6 = web::parse_endpoint("[::1]:9000");
  ASSERT_TRUE(std::holds_alternative<web::Endpoint>(v6));
  EXPECT_EQ(std::get<web::Endpoint>(v6).host, "::1");
  for (const char* bad : {"", "x", "host:", ":80", "80000", "-1", "1.2.3.4:8o"}) {
    auto r = web::parse_endpoint(bad);
    ASSERT_TRUE(std::holds_alternative<std::string>(r)) << bad;
  }
}

TEST(Access, OnlyLoopbackHostsGoWithoutAToken) {
  for (const char* host : {"127.0.0.1", "127.1.2.3", "localhost", "::1"}) EXPECT_TRUE(web::is_loopback(host)) << host;
  for (const char* host : {"0.0.0.0", "192.168.1.10", "10.0.0.1", "::", "example.org", "128.0.0.1", ""})
    EXPECT_FALSE(web::is_loopback(host)) << host;
}

TEST(Access, TokensAreFreshAndMatchOnlyThemselves) {
  const auto a = web::new_token(), b = web::new_token();
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
  EXPECT_TRUE(web::token_matches(a, a));
  EXPECT_FALSE(web::token_matches(a, b));
  EXPECT_FALSE(web::token_matches(a, ""));
  EXPECT_FALSE(web::token_matches(a, a.substr(0, 31)));
  EXPECT_FALSE(web::token_matches(a, a + "0"));
}
