# VLN-CE SFT data for `spikevla finetune data=vlnce data.root=<dir>`: NaVILA-schema annotations over rendered frames.
name: vlnce
root: null                    # folder with the annotation files and the frames they name
train_file: train.json        # [{"video_id", "q", "a", "frames": [...]}], NaVILA LazyVLNCEDataset fields
eval_file: null               # optional held-out annotations (eval/loss, eval/action_accuracy)
episodes: null                # first N records (null: all)
stop_duplicates: 5            # NaVILA RxR: stops duplicated 5x
turn_duplicates: 1            # turn samples repeated (1: NaVILA)
mirror: false                 # add a left-right mirrored copy of every sample (not in NaVILA)
