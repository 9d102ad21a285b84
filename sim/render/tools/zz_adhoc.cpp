#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include "sim/render/Renderer.hpp"
using Eigen::Vector3f; namespace sw = sim::world; namespace sr = sim::render;
int main(){
  auto pose = sw::cameraPoseFromVehicle(Vector3f(0,0,-15), sw::quatFromEuler(sw::degToRad(20), sw::degToRad(-15), 0), 0.0f);
  sw::World w;
  w.enemies.emplace_back(sw::SizeClass::kLarge, sw::Trajectory::hover(Vector3f(6, 3.2f, -16)), 1.0f);
  sw::Bird::Spec b; b.p0_ned = Vector3f(7,-1.5f,-15.5f); b.wander_m=0; b.wingspan_m=0.9f; b.v_mean_ned=Vector3f(0,5,0);
  w.birds.emplace_back(b);
  w.enemies.emplace_back(sw::SizeClass::kSmall, sw::Trajectory::orbit(Vector3f(30,0,-18), 5, 8, true), 0.0f);
  for (int k=0;k<2;k++){
    sr::Appearance look = k==0 ? sr::Appearance{} : sr::Appearance::randomised(1234);
    sr::Renderer r(sr::CameraModel::piCameraV2(), look);
    cv::Mat img; std::vector<sr::GroundTruth> t;
    r.render(pose, w, 0.3, img, t);
    for (auto& g: t) { std::printf("kind %d idx %d box %.1f %.1f %.1f %.1f clipped %d vis %d range %.1f\n", (int)g.kind, g.index, g.x_px,g.y_px,g.w_px,g.h_px,g.clipped,g.visible,g.range_m);
      if (g.visible) cv::rectangle(img, cv::Rect(g.x_px, g.y_px, g.w_px, g.h_px), cv::Scalar(0,0,255), 1); }
    cv::imwrite("/tmp/adhoc/a" + std::to_string(k) + ".png", img);
  }
}
