// Camera gray (thesis eq. 3.4): (R + G2 + B) >> 2 from the 8 MSBs of 12-bit Bayer samples.
#include <gtest/gtest.h>

#include "golden/camera_gray.h"
#include "golden/errors.h"

using namespace stereovp;

TEST(CameraGray, FormulaAddsBeforeShifting) {
  EXPECT_EQ(golden::camera_gray_from_rgb8(255, 255, 255), 191);  // 765 >> 2
  EXPECT_EQ(golden::camera_gray_from_rgb8(1, 1, 2), 1);          // 4 >> 2; shifting first would give 0
  EXPECT_EQ(golden::camera_gray_from_rgb8(0, 0, 0), 0);
  // Only the 8 MSBs of a 12-bit sample count: the low nibble (noise) is dropped.
  EXPECT_EQ(golden::camera_gray_from_bayer12(0xFFF, 0xFFF, 0xFFF), 191);
  EXPECT_EQ(golden::camera_gray_from_bayer12(0x10F, 0x20F, 0x30F), (0x10 + 0x20 + 0x30) >> 2);
}

TEST(CameraGray, ImageChannelOrders) {
  cv::Mat bgr(1, 2, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {10, 20, 200};  // B, G, R
  bgr.at<cv::Vec3b>(0, 1) = {255, 0, 0};
  const cv::Mat g = golden::camera_gray(bgr);
  EXPECT_EQ(g.at<uint8_t>(0, 0), (200 + 20 + 10) >> 2);
  EXPECT_EQ(g.at<uint8_t>(0, 1), 255 >> 2);
  cv::Mat gray(1, 1, CV_8UC1, cv::Scalar(100));
  EXPECT_EQ(golden::camera_gray(gray).at<uint8_t>(0, 0), 300 >> 2);  // R = G = B
  cv::Mat bgra(1, 1, CV_8UC4, cv::Scalar(4, 8, 12, 0));
  EXPECT_EQ(golden::camera_gray(bgra).at<uint8_t>(0, 0), 24 >> 2);
  EXPECT_THROW(golden::camera_gray(cv::Mat(2, 2, CV_16UC1)), InputError);
  EXPECT_THROW(golden::camera_gray(cv::Mat(2, 2, CV_8UC2)), InputError);
}
