<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR">
<context>
    <name>ClassSchema</name>
    <message>
        <location filename="ClassNameTranslation.cpp" line="+12"/>
        <source>background</source>
        <translation>배경</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>substructure</source>
        <translation>하부구조</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>superstructure</source>
        <translation>상부구조</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>parapet</source>
        <translation>난간/방호벽</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unlabelled</source>
        <translation>미분류</translation>
    </message>
</context>
<context>
    <name>ColorModeText</name>
    <message>
        <location filename="../widgets/ColorModeText.cpp" line="+11"/>
        <source>&amp;RGB</source>
        <translation>RGB(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Intensity</source>
        <translation>반사 강도(&amp;I)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Elevation</source>
        <translation>표고(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Class</source>
        <translation>클래스(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Prediction</source>
        <translation>예측(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Prediction e&amp;rrors</source>
        <translation>예측 오류(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;onfidence</source>
        <translation>신뢰도(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Superpoints</source>
        <translation>슈퍼포인트(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Height above ground</source>
        <translation>지면 위 높이(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Linearity</source>
        <translation>선형성(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pla&amp;narity</source>
        <translation>평면성(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sc&amp;attering</source>
        <translation>산란도(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Verticality</source>
        <translation>수직성(&amp;V)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Colour points by their recorded RGB colour</source>
        <translation>기록된 RGB 색으로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by return intensity</source>
        <translation>반사 강도로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by height (z)</source>
        <translation>높이(z)로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by their current class label</source>
        <translation>현재 클래스 레이블로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by the model&apos;s predicted class</source>
        <translation>모델이 예측한 클래스로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Red where the prediction differs from the current label, grey elsewhere</source>
        <translation>예측이 현재 레이블과 다른 곳은 빨간색, 나머지는 회색으로 표시합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by prediction confidence, red (unsure) to green (sure)</source>
        <translation>예측 신뢰도로 점을 색칠합니다. 빨간색(불확실)부터 초록색(확실)까지</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A distinct colour for every superpoint of the chosen level</source>
        <translation>선택한 레벨의 슈퍼포인트마다 다른 색을 씁니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by their height above the ground model of the partition</source>
        <translation>분할의 지면 모델 위 높이로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by the linearity feature</source>
        <translation>선형성 특징으로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by the planarity feature</source>
        <translation>평면성 특징으로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by the scattering feature</source>
        <translation>산란도 특징으로 점을 색칠합니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Colour points by the verticality feature</source>
        <translation>수직성 특징으로 점을 색칠합니다</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/CloudLoader.cpp" line="+118"/>
        <source>%1: not enough memory to load this cloud</source>
        <translation>%1: 이 점군을 불러올 메모리가 부족합니다</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+78"/>
        <source>Trestle - annotation and review of bridge point clouds.
Opens FILE (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV, or a .trestle project) when given. Mouse: left drag rotates, middle drag pans, wheel zooms; Help &gt; Keyboard shortcuts lists the keys.

Example: trestle --screenshot bridge.png --size 1280x800 --color class bridge.ply</source>
        <translation>Trestle - 교량 점군의 주석 작업과 검토.
FILE(PLY, LAS, LAZ, PCD, XYZ/TXT/CSV 또는 .trestle 프로젝트)을 지정하면 엽니다. 마우스: 왼쪽 드래그는 회전, 가운데 드래그는 이동, 휠은 확대/축소입니다. 도움말 &gt; 단축키에서 모든 키를 볼 수 있습니다.

예: trestle --screenshot bridge.png --size 1280x800 --color class bridge.ply</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Point cloud or .trestle project to open.</source>
        <translation>열 점군 또는 .trestle 프로젝트.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Render FILE (whole cloud) to the PNG OUT and exit.</source>
        <translation>FILE(점군 전체)을 PNG 파일 OUT으로 렌더링한 뒤 종료합니다.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Screenshot size in pixels (default 1280x800).</source>
        <translation>스크린샷 크기(픽셀, 기본값 1280x800).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Screenshot colour mode: rgb, intensity, elevation, class, prediction (default: class if labelled, else rgb, intensity, elevation).</source>
        <translation>스크린샷 색상 모드: rgb, intensity, elevation, class, prediction (기본값: 레이블이 있으면 class, 없으면 rgb, intensity, elevation 순).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Screenshot view: top, front, side, iso (default iso).</source>
        <translation>스크린샷 시점: top, front, side, iso (기본값 iso).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Screenshot eye-dome lighting: on or off (default on).</source>
        <translation>스크린샷 아이돔 조명(EDL): on 또는 off (기본값 on).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Screenshot point size in pixels (default 2).</source>
        <translation>스크린샷 점 크기(픽셀, 기본값 2).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Model file for Jobs &gt; Predict and Fine-tune (default: the shipped models/bridge-spt.tmodel, or $TRESTLE_MODEL).</source>
        <translation>작업 &gt; 예측 및 미세 조정에 쓸 모델 파일 (기본값: 함께 설치된 models/bridge-spt.tmodel 또는 $TRESTLE_MODEL).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Testing: once the project FILE is open, paint N strokes through the label history and print &quot;committed ID POINTS MS&quot; after each is journaled.</source>
        <translation>테스트용: 프로젝트 FILE이 열리면 레이블 기록을 통해 N개의 획을 칠하고, 각 획이 저널에 기록될 때마다 &quot;committed ID POINTS MS&quot;를 출력합니다.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Testing: milliseconds between --test-strokes (default 50).</source>
        <translation>테스트용: --test-strokes 사이의 간격(밀리초, 기본값 50).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Interface language, e.g. ko or en (default: Edit &gt; Preferences, else the system locale).</source>
        <translation>인터페이스 언어, 예: ko 또는 en (기본값: 편집 &gt; 환경 설정, 없으면 시스템 로캘).</translation>
    </message>
</context>
<context>
    <name>trestle::gui::AnnotationDocument</name>
    <message>
        <location filename="../app/gui/AnnotationDocument.cpp" line="+69"/>
        <source>the partition is of a cloud of %1 points, this one has %2</source>
        <translation>분할 결과는 점 %1개짜리 점군의 것인데, 이 점군은 점이 %2개입니다</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>the prediction does not match the cloud</source>
        <translation>예측 결과가 점군과 맞지 않습니다</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>the project&apos;s labels do not match the cloud</source>
        <translation>프로젝트의 레이블이 점군과 맞지 않습니다</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>edit %1 names points the cloud does not have</source>
        <translation>편집 %1이(가) 점군에 없는 점을 가리킵니다</translation>
    </message>
    <message>
        <location filename="../app/gui/AnnotationJobs.cpp" line="+81"/>
        <source>there is no cloud to partition</source>
        <translation>분할할 점군이 없습니다</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>another cloud was opened meanwhile</source>
        <translation>그 사이에 다른 점군이 열렸습니다</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+29"/>
        <source>partition the cloud first (Jobs &gt; Partition)</source>
        <translation>먼저 점군을 분할하십시오 (작업 &gt; 분할)</translation>
    </message>
    <message>
        <location line="-12"/>
        <location line="+52"/>
        <source>the cloud or its partition changed meanwhile</source>
        <translation>그 사이에 점군이나 분할 결과가 바뀌었습니다</translation>
    </message>
    <message>
        <location line="-15"/>
        <source>Training epoch %1 of %2</source>
        <translation>학습 에포크 %1/%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Predicting</source>
        <translation>예측 중</translation>
    </message>
    <message>
        <location filename="../app/gui/ExportActions.cpp" line="+80"/>
        <source>PLY (*.ply)</source>
        <translation>PLY (*.ply)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LAS (*.las);;LAZ (*.laz)</source>
        <translation>LAS (*.las);;LAZ (*.laz)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Label list (*.labels *.txt)</source>
        <translation>레이블 목록 (*.labels *.txt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>HTML report (*.html);;JSON report (*.json);;CSV report (*.csv)</source>
        <translation>HTML 보고서 (*.html);;JSON 보고서 (*.json);;CSV 보고서 (*.csv)</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>there is no cloud to export</source>
        <translation>내보낼 점군이 없습니다</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>there is no prediction to evaluate (Jobs &gt; Predict)</source>
        <translation>평가할 예측 결과가 없습니다 (작업 &gt; 예측)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>current labels of %1</source>
        <translation>%1의 현재 레이블</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>model prediction</source>
        <translation>모델 예측</translation>
    </message>
</context>
<context>
    <name>trestle::gui::ClassBars</name>
    <message>
        <location filename="../app/gui/ReviewPanel.cpp" line="+506"/>
        <source>%1: IoU %2, %3 points changed</source>
        <translation>%1: IoU %2, 변경된 점 %3개</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+23"/>
        <source>%1 changed</source>
        <translation>%1개 변경</translation>
    </message>
</context>
<context>
    <name>trestle::gui::JobProgressWidget</name>
    <message>
        <location filename="../app/gui/JobProgressWidget.cpp" line="+30"/>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the running job; nothing it computed so far is kept</source>
        <translation>실행 중인 작업을 멈춥니다. 지금까지 계산한 결과는 남지 않습니다</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelling %1...</source>
        <translation>%1 취소 중...</translation>
    </message>
</context>
<context>
    <name>trestle::gui::JobRunner</name>
    <message>
        <location filename="../app/gui/JobRunner.cpp" line="+116"/>
        <source>not enough memory for this job</source>
        <translation>이 작업에 필요한 메모리가 부족합니다</translation>
    </message>
</context>
<context>
    <name>trestle::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/MainWindow.cpp" line="+56"/>
        <source>&amp;RGB</source>
        <translation>RGB(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Intensity</source>
        <translation>반사 강도(&amp;I)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Elevation</source>
        <translation>표고(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../app/gui/MainWindowSession.cpp" line="+136"/>
        <source>&amp;Class</source>
        <translation>클래스(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Prediction</source>
        <translation>예측(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>E&amp;rror (prediction differs)</source>
        <translation>오류(&amp;R) (예측이 다름)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;onfidence</source>
        <translation>신뢰도(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Superpoints</source>
        <translation>슈퍼포인트(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Height above ground</source>
        <translation>지면 위 높이(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Linearity</source>
        <translation>선형성(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pla&amp;narity</source>
        <translation>평면성(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sc&amp;attering</source>
        <translation>산란도(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Verticality</source>
        <translation>수직성(&amp;V)</translation>
    </message>
    <message>
        <location line="+23"/>
        <location line="+742"/>
        <source>Trestle</source>
        <translation>Trestle</translation>
    </message>
    <message>
        <location line="-678"/>
        <source>%1 finished</source>
        <translation>%1 완료</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 failed.</source>
        <translation>%1 실패.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 cancelled</source>
        <translation>%1 취소됨</translation>
    </message>
    <message>
        <location line="+51"/>
        <location filename="../app/gui/MainWindowSession.cpp" line="-92"/>
        <source>Not painted: %1</source>
        <translation>칠하지 않음: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Project not updated</source>
        <translation>프로젝트가 갱신되지 않았습니다</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Superpoint %1 (level 1), confidence %2</source>
        <translation>슈퍼포인트 %1 (레벨 1), 신뢰도 %2</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>&amp;File</source>
        <translation>파일(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open...</source>
        <translation>열기(&amp;O)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a point cloud (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV) or a Trestle project</source>
        <translation>점군(PLY, LAS, LAZ, PCD, XYZ/TXT/CSV) 또는 Trestle 프로젝트를 엽니다</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open &amp;Recent</source>
        <translation>최근 파일(&amp;R)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open &amp;Project...</source>
        <translation>프로젝트 열기(&amp;P)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a Trestle project (.trestle): cloud, partition, labels, prediction, history</source>
        <translation>Trestle 프로젝트(.trestle)를 엽니다: 점군, 분할, 레이블, 예측, 기록</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Save Project</source>
        <translation>프로젝트 저장(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the session as a project; from then on every stroke is on disk at once</source>
        <translation>세션을 프로젝트로 저장합니다. 그 뒤로는 모든 획이 즉시 디스크에 기록됩니다</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save Project &amp;As...</source>
        <translation>다른 이름으로 프로젝트 저장(&amp;A)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the session as a new project file</source>
        <translation>세션을 새 프로젝트 파일로 저장합니다</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Export</source>
        <translation>내보내기(&amp;E)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Labelled &amp;PLY (x y z intensity class)...</source>
        <translation>레이블 포함 PLY(&amp;P) (x y z intensity class)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Binary PLY with x y z intensity class, as the SPT tooling reads it</source>
        <translation>SPT 도구가 읽는 형식의 x y z intensity class 바이너리 PLY</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Labelled PLY for &amp;CloudCompare...</source>
        <translation>CloudCompare용 레이블 포함 PLY(&amp;C)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Binary PLY with scalar_intensity and scalar_class, which CloudCompare imports as scalar fields</source>
        <translation>CloudCompare가 스칼라 필드로 가져오는 scalar_intensity, scalar_class를 담은 바이너리 PLY</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;LAS with classification...</source>
        <translation>분류 코드 포함 LAS(&amp;L)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>LAS whose classification holds the schema&apos;s LAS codes</source>
        <translation>분류(classification) 필드에 스키마의 LAS 코드를 담은 LAS</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Label &amp;list...</source>
        <translation>레이블 목록(&amp;L)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A text file with one class id per line, in point order</source>
        <translation>점 순서대로 한 줄에 클래스 ID 하나씩 적은 텍스트 파일</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;IoU report...</source>
        <translation>IoU 보고서(&amp;I)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Confusion matrix and per-class IoU of the prediction against the labels (HTML, JSON or CSV)</source>
        <translation>레이블 대비 예측의 혼동 행렬과 클래스별 IoU (HTML, JSON 또는 CSV)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Quit</source>
        <translation>종료(&amp;Q)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Close Trestle</source>
        <translation>Trestle을 닫습니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Edit</source>
        <translation>편집(&amp;E)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;View</source>
        <translation>보기(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Colour by</source>
        <translation>색상 기준(&amp;C)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Colour points by %1</source>
        <translation>점을 %1 기준으로 색칠합니다</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Eye-dome lighting</source>
        <translation>아이돔 조명(EDL)(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shade points by depth differences so edges and surfaces read without normals</source>
        <translation>깊이 차이로 점에 음영을 넣어 법선 없이도 모서리와 면이 드러나게 합니다</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Larger points</source>
        <translation>점 크게(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw points one pixel larger</source>
        <translation>점을 1픽셀 크게 그립니다</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Smaller points</source>
        <translation>점 작게(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw points one pixel smaller</source>
        <translation>점을 1픽셀 작게 그립니다</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Point &amp;budget...</source>
        <translation>표시 점 한도(&amp;B)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How many points are drawn while the camera moves</source>
        <translation>카메라가 움직이는 동안 그릴 점의 수</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Top</source>
        <translation>위(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Front</source>
        <translation>정면(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;ide</source>
        <translation>측면(&amp;I)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Isometric</source>
        <translation>등각(&amp;I)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Look at the whole cloud from the %1</source>
        <translation>점군 전체를 %1에서 봅니다</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Reset view</source>
        <translation>시점 초기화(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame the whole cloud, keeping the direction of view</source>
        <translation>보는 방향은 그대로 두고 점군 전체가 화면에 들어오게 합니다</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show c&amp;lasses</source>
        <translation>클래스 표시(&amp;L)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cl&amp;ip</source>
        <translation>클리핑(&amp;I)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Show or hide the review panel</source>
        <translation>검토 패널을 보이거나 숨깁니다</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;Jobs</source>
        <translation>작업(&amp;J)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Partition</source>
        <translation>분할(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cut the cloud into the superpoint hierarchy the brush and the model work on</source>
        <translation>브러시와 모델이 사용하는 슈퍼포인트 계층으로 점군을 나눕니다</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>P&amp;redict</source>
        <translation>예측(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run the bridge model on the superpoints (needs a partition and a model file)</source>
        <translation>슈퍼포인트에 교량 모델을 실행합니다 (분할 결과와 모델 파일 필요)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Fine-tune and predict</source>
        <translation>미세 조정 후 예측(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Train the model further on the current labels, then predict again</source>
        <translation>현재 레이블로 모델을 추가 학습한 뒤 다시 예측합니다</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Cancel job</source>
        <translation>작업 취소(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the running job</source>
        <translation>실행 중인 작업을 멈춥니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Review</source>
        <translation>검토(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Next most uncertain</source>
        <translation>다음 불확실 항목(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fly to the least confident superpoint not yet reviewed</source>
        <translation>아직 검토하지 않은 슈퍼포인트 중 신뢰도가 가장 낮은 곳으로 이동합니다</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Previous uncertain</source>
        <translation>이전 불확실 항목(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Go back one superpoint along the walk of uncertain ones</source>
        <translation>불확실한 슈퍼포인트 순회에서 한 단계 뒤로 갑니다</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Show &amp;all points</source>
        <translation>모든 점 표시(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drop the confusion matrix cell filter</source>
        <translation>혼동 행렬 셀 필터를 해제합니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Help</source>
        <translation>도움말(&amp;H)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Keyboard shortcuts</source>
        <translation>단축키(&amp;K)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>List every key and mouse gesture</source>
        <translation>모든 키와 마우스 동작을 보여 줍니다</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;About Trestle</source>
        <translation>Trestle 정보(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Version and purpose of Trestle</source>
        <translation>Trestle의 버전과 용도</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>About Trestle</source>
        <translation>Trestle 정보</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Trestle %1&lt;/b&gt;&lt;p&gt;Annotation and review of bridge point clouds with superpoints.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Trestle %1&lt;/b&gt;&lt;p&gt;슈퍼포인트를 이용한 교량 점군 주석 작업과 검토.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Keyboard shortcuts</source>
        <translation>단축키</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Key</source>
        <translation>키</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Action</source>
        <translation>동작</translation>
    </message>
    <message>
        <location line="+21"/>
        <source> or </source>
        <translation> 또는 </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Left drag</source>
        <translation>왼쪽 드래그</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rotate the camera (paint while the brush is on)</source>
        <translation>카메라 회전 (브러시가 켜져 있으면 칠하기)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Middle drag / Shift+left drag</source>
        <translation>가운데 드래그 / Shift+왼쪽 드래그</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pan</source>
        <translation>이동</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel / right drag</source>
        <translation>휠 / 오른쪽 드래그</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Zoom</source>
        <translation>확대/축소</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+wheel</source>
        <translation>Ctrl+휠</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Brush radius</source>
        <translation>브러시 반경</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ctrl+left drag</source>
        <translation>Ctrl+왼쪽 드래그</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Roll</source>
        <translation>롤 회전</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Open point cloud</source>
        <translation>점군 열기</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Point clouds and projects (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts *.trestle);;PLY (*.ply);;LAS and LAZ (*.las *.laz);;PCD (*.pcd);;ASCII (*.xyz *.txt *.csv *.asc *.pts);;Trestle projects (*.trestle);;All files (*)</source>
        <translation>점군 및 프로젝트 (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts *.trestle);;PLY (*.ply);;LAS 및 LAZ (*.las *.laz);;PCD (*.pcd);;ASCII (*.xyz *.txt *.csv *.asc *.pts);;Trestle 프로젝트 (*.trestle);;모든 파일 (*)</translation>
    </message>
    <message>
        <location line="+18"/>
        <location filename="../app/gui/MainWindowSession.cpp" line="+248"/>
        <source>Busy: wait for the running job or load to end</source>
        <translation>사용 중: 실행 중인 작업이나 불러오기가 끝날 때까지 기다리십시오</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Loading %1</source>
        <translation>%1 불러오는 중</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Opening point cloud</source>
        <translation>점군 여는 중</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Loaded in %1 s</source>
        <translation>%1초 만에 불러옴</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Cannot open point cloud</source>
        <translation>점군을 열 수 없습니다</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../app/gui/MainWindowSession.cpp" line="+12"/>
        <source>Could not open %1.</source>
        <translation>%1을(를) 열 수 없습니다.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Loading %1 cancelled</source>
        <translation>%1 불러오기 취소됨</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>%1[*] - Trestle</source>
        <translation>%1[*] - Trestle</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No cloud - File &gt; Open (Ctrl+O) or drop a file here</source>
        <translation>점군 없음 - 파일 &gt; 열기(Ctrl+O) 또는 여기에 파일을 끌어다 놓으십시오</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 points</source>
        <translation>점 %1개</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Colour: %1</source>
        <translation>색상: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Point budget</source>
        <translation>표시 점 한도</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points drawn while the camera moves (millions):</source>
        <translation>카메라가 움직이는 동안 그릴 점 수(백만 단위):</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Unsaved labels</source>
        <translation>저장하지 않은 레이블</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n stroke(s) are not in a project. Save them before closing?</source>
        <translation>
            <numerusform>획 %n개가 프로젝트에 저장되지 않았습니다. 닫기 전에 저장하시겠습니까?</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/MainWindowSession.cpp" line="-193"/>
        <source>&amp;Annotate</source>
        <translation>주석(&amp;A)</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>raw points</source>
        <translation>개별 점</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>level %1</source>
        <translation>레벨 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Class: %1, %2, radius %3 px</source>
        <translation>클래스: %1, %2, 반경 %3 px</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Brush off (B) - %1</source>
        <translation>브러시 꺼짐 (B) - %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> [locked]</source>
        <translation> [잠김]</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stroke: %1 points</source>
        <translation>획: 점 %1개</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Point %1</source>
        <translation>점 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Superpoint %1: %2 points</source>
        <translation>슈퍼포인트 %1: 점 %2개</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Repaint &amp;only</source>
        <translation>다음만 덧칠(&amp;O)</translation>
    </message>
    <message>
        <location line="+42"/>
        <location line="+267"/>
        <source>Busy: %1 is running</source>
        <translation>사용 중: %1 실행 중</translation>
    </message>
    <message>
        <location line="-256"/>
        <source>%1 cannot start.</source>
        <translation>%1을(를) 시작할 수 없습니다.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is running; wait for it or cancel it (Shift+Esc)</source>
        <translation>%1 실행 중입니다. 끝날 때까지 기다리거나 취소하십시오 (Shift+Esc)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Partition</source>
        <translation>분할</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+5"/>
        <source>Predict</source>
        <translation>예측</translation>
    </message>
    <message>
        <location line="-4"/>
        <location line="+15"/>
        <source>No model file was found.</source>
        <translation>모델 파일을 찾지 못했습니다.</translation>
    </message>
    <message>
        <location line="-14"/>
        <location line="+15"/>
        <source>Put a model at share/trestle/models/bridge-spt.tmodel or set TRESTLE_MODEL.</source>
        <translation>share/trestle/models/bridge-spt.tmodel에 모델을 두거나 TRESTLE_MODEL을 설정하십시오.</translation>
    </message>
    <message>
        <location line="-2"/>
        <location line="+6"/>
        <source>Fine-tune</source>
        <translation>미세 조정</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>labels</source>
        <translation>레이블</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export</source>
        <translation>내보내기</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export to %1</source>
        <translation>%1(으)로 내보내기</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Every superpoint with a prediction has been reviewed</source>
        <translation>예측이 있는 슈퍼포인트를 모두 검토했습니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open project</source>
        <translation>프로젝트 열기</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Trestle projects (*.trestle);;All files (*)</source>
        <translation>Trestle 프로젝트 (*.trestle);;모든 파일 (*)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Cannot open project</source>
        <translation>프로젝트를 열 수 없습니다</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Checking the cloud of %1</source>
        <translation>%1의 점군 확인 중</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Cloud changed</source>
        <translation>점군이 바뀌었습니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The cloud of %1 is missing:
%2</source>
        <translation>%1의 점군이 없습니다:
%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The cloud of %1 changed on disk since the project was saved:
%2</source>
        <translation>프로젝트를 저장한 뒤 %1의 점군 파일이 바뀌었습니다:
%2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Point the project at the right copy of the cloud, or open it with the changed file if you know the points are the same.</source>
        <translation>프로젝트가 올바른 점군 사본을 가리키게 하거나, 점이 같다는 것을 안다면 바뀐 파일로 그대로 여십시오.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Relocate...</source>
        <translation>위치 지정(&amp;R)...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open &amp;anyway</source>
        <translation>그래도 열기(&amp;A)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Where is %1?</source>
        <translation>%1은(는) 어디에 있습니까?</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Point clouds (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts);;All files (*)</source>
        <translation>점군 (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts);;모든 파일 (*)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Open project %1</source>
        <translation>프로젝트 %1 열기</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Opening %1</source>
        <translation>%1 여는 중</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Save project</source>
        <translation>프로젝트 저장</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Trestle projects (*.trestle)</source>
        <translation>Trestle 프로젝트 (*.trestle)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The project %1 is unchanged and still records every stroke.</source>
        <translation>프로젝트 %1은(는) 바뀌지 않았으며 계속 모든 획을 기록합니다.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Nothing was written; the labels are still only in this window.</source>
        <translation>아무것도 기록되지 않았습니다. 레이블은 아직 이 창에만 있습니다.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Project not saved</source>
        <translation>프로젝트를 저장하지 못했습니다</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save %1.</source>
        <translation>%1을(를) 저장할 수 없습니다.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saved %1</source>
        <translation>%1 저장됨</translation>
    </message>
    <message>
        <location filename="../app/gui/MainWindowTools.cpp" line="+60"/>
        <source>Le&amp;gend</source>
        <translation>범례(&amp;G)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show what the colours of the current mode mean</source>
        <translation>현재 색상 모드의 색이 무엇을 뜻하는지 표시합니다</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Orientation gizmo</source>
        <translation>방향 기즈모(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the axes in a corner of the view; click an axis to look along it, drag to turn the camera</source>
        <translation>뷰 모서리에 좌표축을 표시합니다. 축을 클릭하면 그 축 방향으로 보고, 끌면 카메라가 회전합니다</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Toolbars</source>
        <translation>도구 모음(&amp;T)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Show or hide the class palette</source>
        <translation>클래스 팔레트를 표시하거나 숨깁니다</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show or hide the brush toolbar (level, mode, radius)</source>
        <translation>브러시 도구 모음(레벨, 모드, 반경)을 표시하거나 숨깁니다</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Every point shown</source>
        <translation>모든 점 표시됨</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Showing only points labelled %1 and predicted %2 (Alt+M shows all)</source>
        <translation>레이블이 %1이고 예측이 %2인 점만 표시 중 (Alt+M: 모두 표시)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The project&apos;s clip region was not restored: %1</source>
        <translation>프로젝트의 클리핑 영역을 복원하지 못했습니다: %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>This is the first superpoint of the walk</source>
        <translation>순회의 첫 번째 슈퍼포인트입니다</translation>
    </message>
</context>
<context>
    <name>trestle::gui::PreferencesDialog</name>
    <message>
        <location filename="../app/gui/PreferencesDialog.cpp" line="+54"/>
        <source>Preferences</source>
        <translation>환경 설정</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>System default (%1)</source>
        <translation>시스템 기본값 (%1)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source> million points</source>
        <translation> 백만 점</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points drawn while the camera moves; the whole cloud is drawn once it rests. Lower it on a slow graphics card.</source>
        <translation>카메라가 움직이는 동안 그릴 점의 수입니다. 카메라가 멈추면 점군 전체를 그립니다. 그래픽 카드가 느리면 낮추십시오.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Language:</source>
        <translation>언어(&amp;L):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point &amp;budget:</source>
        <translation>표시 점 한도(&amp;B):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point &amp;size:</source>
        <translation>점 크기(&amp;S):</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The language changes when Trestle starts again; the view settings apply at once.</source>
        <translation>언어는 Trestle을 다시 시작할 때 바뀌고, 보기 설정은 바로 적용됩니다.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Language</source>
        <translation>언어</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trestle will use %1 when it starts again.</source>
        <translation>Trestle을 다시 시작하면 %1(으)로 표시됩니다.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Preferences...</source>
        <translation>환경 설정(&amp;P)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Language, point budget and point size</source>
        <translation>언어, 표시 점 한도, 점 크기</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&amp;Edit</source>
        <translation>편집(&amp;E)</translation>
    </message>
</context>
<context>
    <name>trestle::gui::ProjectController</name>
    <message>
        <location filename="../app/gui/ProjectController.cpp" line="+116"/>
        <source>The edit could not be written to %1: %2. It is kept in memory; save the project elsewhere (File &gt; Save Project As).</source>
        <translation>편집 내용을 %1에 기록할 수 없습니다: %2. 편집 내용은 메모리에 남아 있으니 프로젝트를 다른 곳에 저장하십시오 (파일 &gt; 다른 이름으로 프로젝트 저장).</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>The clip region could not be written to %1: %2.</source>
        <translation>클리핑 영역을 %1에 기록하지 못했습니다: %2.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>there is no cloud to save</source>
        <translation>저장할 점군이 없습니다</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>the cloud &quot;%1&quot; is not a file; a project refers to its cloud by file, so export the cloud first (File &gt; Export) and open that file</source>
        <translation>점군 &quot;%1&quot;은(는) 파일이 아닙니다. 프로젝트는 점군을 파일로 참조하므로 먼저 점군을 내보낸 뒤(파일 &gt; 내보내기) 그 파일을 여십시오</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>the project was not saved (%1); any earlier file of that name is unchanged</source>
        <translation>프로젝트를 저장하지 못했습니다(%1). 같은 이름의 기존 파일은 바뀌지 않았습니다</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the document has no project file yet; use Save Project As</source>
        <translation>아직 프로젝트 파일이 없습니다. 다른 이름으로 프로젝트 저장을 사용하십시오</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Reading %1</source>
        <translation>%1 읽는 중</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Reading the project</source>
        <translation>프로젝트 읽는 중</translation>
    </message>
</context>
<context>
    <name>trestle::gui::RecentFiles</name>
    <message>
        <location filename="../app/gui/RecentFiles.cpp" line="+72"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>(none)</source>
        <translation>(없음)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Clear list</source>
        <translation>목록 지우기</translation>
    </message>
</context>
<context>
    <name>trestle::gui::ReviewPanel</name>
    <message>
        <location filename="../app/gui/ReviewPanel.cpp" line="-522"/>
        <source>n/a</source>
        <translation>해당 없음</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+1"/>
        <source>%1 M</source>
        <translation>%1 M</translation>
    </message>
    <message>
        <source>%1 k</source>
        <translation>%1 k</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Review</source>
        <translation>검토</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&lt;b&gt;Confusion&lt;/b&gt; (rows: labels, columns: prediction)</source>
        <translation>&lt;b&gt;혼동 행렬&lt;/b&gt; (행: 레이블, 열: 예측)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Counts</source>
        <translation>개수</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Row %</source>
        <translation>행 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Each cell as a share of its row: where the points of a label went</source>
        <translation>각 셀을 행에 대한 비율로: 한 레이블의 점들이 어디로 갔는지</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Show all points</source>
        <translation>모든 점 표시</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drop the matrix cell filter: every point is shown again</source>
        <translation>행렬 셀 필터를 해제합니다: 모든 점이 다시 표시됩니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Points by current label (rows) and prediction (columns); click a cell to show only its points</source>
        <translation>현재 레이블(행)과 예측(열)별 점 수; 셀을 클릭하면 그 점들만 표시합니다</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+314"/>
        <source>unlabelled</source>
        <translation>미분류</translation>
    </message>
    <message>
        <location line="-308"/>
        <location line="+243"/>
        <source>other</source>
        <translation>기타</translation>
    </message>
    <message>
        <location line="-241"/>
        <source>predicted %1</source>
        <translation>%1(으)로 예측</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>predicted as no class of the schema</source>
        <translation>스키마의 어느 클래스로도 예측되지 않음</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&lt;b&gt;IoU per class&lt;/b&gt; and points changed</source>
        <translation>&lt;b&gt;클래스별 IoU&lt;/b&gt; 및 변경된 점</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;Least confident superpoints&lt;/b&gt;</source>
        <translation>&lt;b&gt;신뢰도가 가장 낮은 슈퍼포인트&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The walk through the least confident superpoints: N goes on, Shift+N goes back, a click flies to one</source>
        <translation>신뢰도가 가장 낮은 슈퍼포인트 순회: N은 다음, Shift+N은 이전, 클릭하면 그곳으로 이동합니다</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Previous</source>
        <translation>이전</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Next most uncertain</source>
        <translation>다음 불확실 항목</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fly to the least confident superpoint not yet reviewed</source>
        <translation>아직 검토하지 않은 슈퍼포인트 중 신뢰도가 가장 낮은 곳으로 이동합니다</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Back (%1)</source>
        <translation>뒤로 (%1)</translation>
    </message>
    <message>
        <location line="+94"/>
        <source>%1 points (%2 of the row)</source>
        <translation>점 %1개 (행의 %2)</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Superpoint %1, confidence %2 (seen)</source>
        <translation>슈퍼포인트 %1, 신뢰도 %2 (확인함)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Superpoint %1, confidence %2</source>
        <translation>슈퍼포인트 %1, 신뢰도 %2</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>No cloud.</source>
        <translation>점군이 없습니다.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No prediction yet: run Jobs &gt; Predict to compare it with the labels.</source>
        <translation>아직 예측이 없습니다. 작업 &gt; 예측을 실행하면 레이블과 비교할 수 있습니다.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mIoU %1, accuracy %2 of the labelled points.</source>
        <translation>레이블이 있는 점 기준 mIoU %1, 정확도 %2.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 points changed.</source>
        <translation>점 %1개가 바뀌었습니다.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 of %2 superpoints reviewed.</source>
        <translation>슈퍼포인트 %2개 중 %1개 검토함.</translation>
    </message>
</context>
<context>
    <name>trestle::gui::StartScreen</name>
    <message>
        <location filename="../app/gui/StartScreen.cpp" line="+29"/>
        <source>&lt;h1&gt;Trestle&lt;/h1&gt;&lt;p&gt;Annotate and review bridge point clouds, superpoint by superpoint.&lt;/p&gt;</source>
        <translation>&lt;h1&gt;Trestle&lt;/h1&gt;&lt;p&gt;교량 점군을 슈퍼포인트 단위로 주석하고 검토합니다.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Open a point cloud or project... (Ctrl+O)</source>
        <translation>점군 또는 프로젝트 열기... (Ctrl+O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PLY, LAS, LAZ, PCD, XYZ/TXT/CSV or a Trestle project; dropping a file on the window opens it too</source>
        <translation>PLY, LAS, LAZ, PCD, XYZ/TXT/CSV 또는 Trestle 프로젝트; 창에 파일을 끌어다 놓아도 열립니다</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open the demo bridge</source>
        <translation>데모 교량 열기</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A simulated girder bridge with its labels, to try every tool on</source>
        <translation>레이블이 있는 시뮬레이션 거더교로, 모든 도구를 시험해 볼 수 있습니다</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;Recent files&lt;/b&gt;</source>
        <translation>&lt;b&gt;최근 파일&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>(none yet)</source>
        <translation>(아직 없음)</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::BrushBar</name>
    <message>
        <location filename="../widgets/ClassPalette.cpp" line="+225"/>
        <location line="+6"/>
        <source>Brush</source>
        <translation>브러시</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> Level </source>
        <translation> 레벨 </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raw</source>
        <translation>개별 점</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1</source>
        <translation>1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>2</source>
        <translation>2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>3</source>
        <translation>3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> Mode </source>
        <translation> 모드 </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Circle</source>
        <translation>원형</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paint with the circle (%1 toggles the lasso)</source>
        <translation>원형 브러시로 칠합니다 (%1: 올가미 전환)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lasso</source>
        <translation>올가미</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>See-through</source>
        <translation>투과</translation>
    </message>
    <message>
        <location line="+16"/>
        <source> Radius </source>
        <translation> 반경 </translation>
    </message>
    <message>
        <location line="+4"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Brush radius in pixels ([ and ], or Ctrl+wheel over the view)</source>
        <translation>브러시 반경(픽셀) ([ 와 ], 또는 뷰 위에서 Ctrl+휠)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Which points the brush may repaint (Ctrl+Alt+A any, Ctrl+Alt+1.. only that class)</source>
        <translation>브러시가 다시 칠할 수 있는 점 (Ctrl+Alt+A 모두, Ctrl+Alt+1.. 해당 클래스만)</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::BrushTool</name>
    <message>
        <location filename="../widgets/BrushTool.cpp" line="+170"/>
        <source>&amp;Brush</source>
        <translation>브러시(&amp;B)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paint classes onto whole superpoints with the left mouse button</source>
        <translation>마우스 왼쪽 버튼으로 슈퍼포인트 전체에 클래스를 칠합니다</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Raw &amp;points</source>
        <translation>개별 점(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Superpoint level &amp;1</source>
        <translation>슈퍼포인트 레벨 &amp;1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Superpoint level &amp;2</source>
        <translation>슈퍼포인트 레벨 &amp;2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Superpoint level &amp;3</source>
        <translation>슈퍼포인트 레벨 &amp;3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Paint single points</source>
        <translation>점을 하나씩 칠합니다</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint whole superpoints of level %1</source>
        <translation>레벨 %1 슈퍼포인트를 통째로 칠합니다</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Smaller brush</source>
        <translation>브러시 작게</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Make the brush radius smaller (Ctrl+wheel too)</source>
        <translation>브러시 반경을 줄입니다 (Ctrl+휠도 가능)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Larger brush</source>
        <translation>브러시 크게</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Make the brush radius larger (Ctrl+wheel too)</source>
        <translation>브러시 반경을 늘립니다 (Ctrl+휠도 가능)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;See-through brush</source>
        <translation>투과 브러시(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paint every point under the brush, also those hidden behind the front surface</source>
        <translation>앞면 뒤에 가려진 점까지 브러시 아래의 모든 점을 칠합니다</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Lasso fill</source>
        <translation>올가미 채우기(&amp;L)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw an outline with the left mouse button and paint everything inside it</source>
        <translation>마우스 왼쪽 버튼으로 윤곽을 그려 그 안을 모두 칠합니다</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Undo stroke</source>
        <translation>획 취소(&amp;U)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Undo the last label edit</source>
        <translation>마지막 레이블 편집을 취소합니다</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo stroke</source>
        <translation>획 다시 실행(&amp;R)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Redo the last undone label edit</source>
        <translation>마지막으로 취소한 레이블 편집을 다시 실행합니다</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Repaint &amp;any class</source>
        <translation>모든 클래스 덧칠(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The brush repaints points of every class</source>
        <translation>브러시가 모든 클래스의 점을 다시 칠합니다</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Unlabelled (erase)</source>
        <translation>미분류(지우기)(&amp;U)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paint the class &quot;%1&quot;</source>
        <translation>&quot;%1&quot; 클래스를 칠합니다</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Repaint only &quot;%1&quot;</source>
        <translation>&quot;%1&quot;만 덧칠</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The brush changes only points that are now &quot;%1&quot;</source>
        <translation>브러시가 현재 &quot;%1&quot;인 점만 바꿉니다</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>A job is running; the labels cannot change now.</source>
        <translation>작업이 실행 중이어서 지금은 레이블을 바꿀 수 없습니다.</translation>
    </message>
    <message>
        <location line="+240"/>
        <source>Nothing to paint: open a cloud first.</source>
        <translation>칠할 대상이 없습니다. 먼저 점군을 여십시오.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>The brush cannot paint: %1</source>
        <translation>브러시로 칠할 수 없습니다: %1</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::ClassPalette</name>
    <message>
        <location filename="../widgets/ClassPalette.cpp" line="-226"/>
        <source>Classes</source>
        <translation>클래스</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Click a class to paint with it; Shift+click hides it, Ctrl+click shows it alone</source>
        <translation>클래스를 클릭하면 그 클래스로 칠합니다; Shift+클릭은 숨기기, Ctrl+클릭은 그 클래스만 표시</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>unlabelled</source>
        <translation>미분류</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paint &quot;%1&quot; (%2). Shift+click: hide or show it; Ctrl+click: show it alone (again: every class).</source>
        <translation>&quot;%1&quot; 칠하기 (%2). Shift+클릭: 숨기기/표시; Ctrl+클릭: 이 클래스만 표시 (다시 누르면 모든 클래스).</translation>
    </message>
    <message>
        <location line="+76"/>
        <source>%1  (%2)
%3 points</source>
        <translation>%1  (%2)
점 %3개</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::ClassVisibilityActions</name>
    <message>
        <location filename="../widgets/ClassVisibilityActions.cpp" line="+18"/>
        <source>Show &amp;all classes</source>
        <translation>모든 클래스 표시(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw the points of every class (Shift+F12)</source>
        <translation>모든 클래스의 점을 그립니다 (Shift+F12)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Show &quot;%1&quot;</source>
        <translation>&quot;%1&quot; 표시</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show or hide the points of &quot;%1&quot; (%2)</source>
        <translation>&quot;%1&quot;의 점을 보이거나 숨깁니다 (%2)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Only &quot;%1&quot;</source>
        <translation>&quot;%1&quot;만</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show only the points of &quot;%1&quot;; again to show all (%2)</source>
        <translation>&quot;%1&quot;의 점만 표시합니다. 다시 누르면 모두 표시 (%2)</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::ClipActions</name>
    <message>
        <location filename="../widgets/ClipActions.cpp" line="+30"/>
        <source>Clip &amp;box</source>
        <translation>클리핑 상자(&amp;B)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show and paint only the points inside a box (the middle of the cloud at first)</source>
        <translation>상자 안의 점만 표시하고 칠합니다 (처음에는 점군의 가운데)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Clip &amp;slab</source>
        <translation>클리핑 슬래브(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show and paint only the points between two horizontal planes (the lower half of the cloud at first: what lies under a deck)</source>
        <translation>두 수평면 사이의 점만 표시하고 칠합니다 (처음에는 점군 높이의 아래쪽 절반: 상판 아래에 있는 것)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;Invert clip</source>
        <translation>클리핑 반전(&amp;I)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Keep the points outside the box or slab instead</source>
        <translation>대신 상자나 슬래브 바깥의 점을 남깁니다</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Paint only inside the clip (show the rest dimmed)</source>
        <translation>클리핑 안쪽만 칠하기 (나머지는 흐리게 표시)(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Draw the points outside the clip dimmed, as context; the brush still paints only inside</source>
        <translation>클리핑 바깥의 점을 맥락으로 흐리게 그립니다; 브러시는 여전히 안쪽만 칠합니다</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Upper face up</source>
        <translation>윗면 위로</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Upper face down</source>
        <translation>윗면 아래로</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lower face up</source>
        <translation>아랫면 위로</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lower face down</source>
        <translation>아랫면 아래로</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move along -x</source>
        <translation>-x 방향으로 이동</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move along +x</source>
        <translation>+x 방향으로 이동</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move along +y</source>
        <translation>+y 방향으로 이동</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move along -y</source>
        <translation>-y 방향으로 이동</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Grow</source>
        <translation>키우기</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shrink</source>
        <translation>줄이기</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 (the clip box or slab)</source>
        <translation>%1 (클리핑 상자 또는 슬래브)</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::CloudLoader</name>
    <message>
        <location filename="../widgets/CloudLoader.cpp" line="+31"/>
        <source>%1: the file holds no points</source>
        <translation>%1: 파일에 점이 없습니다</translation>
    </message>
</context>
<context>
    <name>trestle::widgets::ViewLegend</name>
    <message>
        <location filename="../widgets/ViewLegend.cpp" line="+54"/>
        <source>Class</source>
        <translation>클래스</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Prediction</source>
        <translation>예측</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>unlabelled</source>
        <translation>미분류</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Error</source>
        <translation>오류</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>prediction differs from the label</source>
        <translation>예측이 레이블과 다름</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>agrees, or unlabelled</source>
        <translation>일치, 또는 미분류</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Confidence</source>
        <translation>신뢰도</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 unsure</source>
        <translation>%1 불확실</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 sure</source>
        <translation>%1 확실</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Elevation</source>
        <translation>표고</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+14"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Intensity</source>
        <translation>반사 강도</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Height above ground</source>
        <translation>지면 위 높이</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Linearity</source>
        <translation>선형성</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Planarity</source>
        <translation>평면성</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Scattering</source>
        <translation>산란도</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Verticality</source>
        <translation>수직성</translation>
    </message>
    <message>
        <location line="+28"/>
        <location line="+62"/>
        <source> (hidden)</source>
        <translation> (숨김)</translation>
    </message>
</context>
</TS>
