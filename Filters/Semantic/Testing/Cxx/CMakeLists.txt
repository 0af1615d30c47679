selfsim_add_gtests(TestSemanticSignature TestSemanticLabeling TestSemanticEditing)
# The labeling tests check the trees against XGBoost's own predictions and read the file's JSON.
target_link_libraries(TestSemanticLabeling PRIVATE xgboost::xgboost nlohmann_json::nlohmann_json)
