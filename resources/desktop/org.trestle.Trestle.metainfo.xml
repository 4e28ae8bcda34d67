<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.trestle.Trestle</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>Trestle</name>
  <summary>Annotate and review bridge point clouds</summary>
  <summary xml:lang="ko">교량 점군 주석 및 검토</summary>
  <description>
    <p>
      Trestle opens registered UAV-LiDAR point clouds of bridges, cuts them into a hierarchy of
      superpoints, predicts the bridge components with a Superpoint Transformer, and lets an
      engineer correct the four classes (background, substructure, superstructure, parapet)
      with a brush that paints whole superpoints. It exports corrected training labels and IoU
      reports, and generates synthetic training data from bridge meshes.
    </p>
  </description>
  <launchable type="desktop-id">org.trestle.Trestle.desktop</launchable>
  <provides>
    <binary>trestle</binary>
    <binary>trestle-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2026-12-12"/>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
