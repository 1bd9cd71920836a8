// Shared behaviour of the six classifiers: exact save/load round trips, rejection of
// truncated, corrupt and foreign model streams, input checks, tiny sets, thread counts.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>

#include "isense/core/error.hpp"
#include "isense/har/bdm.hpp"
#include "isense/har/dtw.hpp"
#include "isense/har/knn.hpp"
#include "isense/har/lsm.hpp"
#include "isense/har/rba.hpp"
#include "models_synthetic.hpp"

namespace isense::har {
namespace {

using Factory = std::function<std::unique_ptr<Classifier>(const ClassifierOptions&)>;

struct Model {
  std::string name;
  Factory make;
};

std::vector<Model> models() {
  return {{"bdm", [](const ClassifierOptions& o) { return std::make_unique<Bdm>(o); }},
          {"rba", [](const ClassifierOptions& o) { return std::make_unique<Rba>(o); }},
          {"lsm", [](const ClassifierOptions& o) { return std::make_unique<Lsm>(o); }},
          {"knn", [](const ClassifierOptions& o) { return std::make_unique<Knn>(o); }},
          {"dtw1", [](const ClassifierOptions& o) { return std::make_unique<Dtw1>(o); }},
          {"dtw2", [](const ClassifierOptions& o) { return std::make_unique<Dtw2>(o); }}};
}

class EachModel : public ::testing::TestWithParam<Model> {
 protected:
  // 5 classes (class 4 absent) in 6-D, 20 per class.
  testing::LabelledSet train = testing::pca_like_set(4, 20, 6, 0.1, 5);
  testing::LabelledSet test = testing::pca_like_set(4, 10, 6, 0.1, 6);
  std::unique_ptr<Classifier> fitted(const ClassifierOptions& o = {}) const {
    auto c = GetParam().make(o);
    c->fit(train.X, train.y, 5);
    return c;
  }
  static std::string saved(const Classifier& c) {
    std::ostringstream out;
    c.save(out);
    return out.str();
  }
};

TEST_P(EachModel, NameDimensionsAndClone) {
  const auto c = fitted();
  EXPECT_EQ(c->name(), GetParam().name);
  EXPECT_EQ(c->num_classes(), 5);
  EXPECT_EQ(c->num_features(), 6);
  const auto fresh = c->clone_unfitted();
  EXPECT_EQ(fresh->name(), c->name());
  EXPECT_EQ(fresh->num_features(), 0);
  EXPECT_THROW(fresh->scores(test.X), std::logic_error);
}

TEST_P(EachModel, SaveLoadRoundTripIsExact) {
  const auto c = fitted();
  const std::string text = saved(*c);
  auto loaded = GetParam().make({});
  std::istringstream in(text + "trailing data stays unread");
  loaded->load(in);
  EXPECT_EQ(loaded->scores(test.X), c->scores(test.X));  // bit-identical
  EXPECT_EQ(loaded->predict(test.X), c->predict(test.X));
  EXPECT_EQ(saved(*loaded), text);
  std::string rest;
  in >> rest;
  EXPECT_EQ(rest, "trailing");
}

TEST_P(EachModel, EveryTruncationIsRejected) {
  const std::string text = saved(*fitted());
  for (std::size_t len = 0; len + 1 < text.size(); len += 1 + len / 64) {
    std::istringstream in(text.substr(0, len));
    auto c = GetParam().make({});
    EXPECT_THROW(c->load(in), core::InputError) << "prefix of " << len << " characters";
  }
}

TEST_P(EachModel, ForeignNameWrongVersionAndGarbageAreRejected) {
  const std::string text = saved(*fitted());
  const std::string name = GetParam().name;
  auto expect_rejected = [&](const std::string& s, const char* what) {
    std::istringstream in(s);
    auto c = GetParam().make({});
    try {
      c->load(in);
      ADD_FAILURE() << what << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), "model");
      EXPECT_EQ(e.field(), name);
      EXPECT_NE(e.reason().find("truncated or corrupt"), std::string::npos) << e.what();
    }
  };
  std::string other = text;
  other.replace(0, name.size(), name == "lsm" ? "bdm" : "lsm");
  expect_rejected(other, "foreign name");
  std::string version = text;
  version.replace(name.size() + 1, 1, "9");
  expect_rejected(version, "version 9");
  std::string garbage = text;
  garbage.replace(garbage.find("\nmatrix") + 1, 6, "matrxx");
  expect_rejected(garbage, "misspelt keyword");
  std::string number = text;
  const auto last_line = number.rfind('\n', number.rfind("end ") - 2);
  number.replace(last_line + 1, 1, "x");
  expect_rejected(number, "non-number");
}

TEST_P(EachModel, InputChecks) {
  const auto c = fitted();
  EXPECT_THROW(c->scores(Eigen::MatrixXd::Zero(2, 5)), std::invalid_argument);
  Eigen::MatrixXd nan = test.X.topRows(2);
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(c->predict(nan), std::invalid_argument);
  auto fresh = GetParam().make({});
  EXPECT_THROW(fresh->fit(train.X, train.y, 3), std::invalid_argument);  // label 3 ≥ 3
  EXPECT_THROW(fresh->fit(Eigen::MatrixXd(0, 6), Eigen::VectorXi(0), 5), std::invalid_argument);
  EXPECT_EQ(c->scores(Eigen::MatrixXd(0, 6)).rows(), 0);
}

TEST_P(EachModel, AbsentClassIsNeverPredictedAndScoresAreFinite) {
  const auto c = fitted();
  const Eigen::MatrixXd s = c->scores(test.X);
  EXPECT_TRUE(s.allFinite());
  EXPECT_TRUE((c->predict(test.X).array() != 4).all());
}

TEST_P(EachModel, OneVectorPerClass) {
  auto c = GetParam().make({});
  const Eigen::MatrixXd X = train.X.topRows(4);  // rows 0..3 are classes 0..3
  c->fit(X, train.y.head(4), 4);
  EXPECT_EQ(c->predict(X), train.y.head(4));
  EXPECT_TRUE(c->scores(test.X).allFinite());
}

TEST_P(EachModel, ThreadCountDoesNotChangeResults) {
  ClassifierOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const testing::LabelledSet big = testing::pca_like_set(4, 200, 6, 0.1, 9);
  EXPECT_EQ(fitted(one)->scores(big.X), fitted(two)->scores(big.X));
}

INSTANTIATE_TEST_SUITE_P(Models, EachModel, ::testing::ValuesIn(models()),
                         [](const auto& info) { return info.param.name; });

TEST(ClassifierOptions, ConstructorsValidate) {
  ClassifierOptions o;
  o.knn_k = 0;
  EXPECT_THROW(Knn{o}, std::invalid_argument);
  o = {};
  o.bdm_ridge = -1.0;
  EXPECT_THROW(Bdm{o}, std::invalid_argument);
  o = {};
  o.dtw_window = -2;
  EXPECT_THROW(Dtw2{o}, std::invalid_argument);
}

}  // namespace
}  // namespace isense::har
